# headless: the OSMesa context, offscreen frames, and the 'render', 'record' and 'demo' commands.
# Uses OSMesa (opened with dlopen when the first offscreen context is made: see osmesa_context.cpp)
# and glad, never libGL (with both, GL calls can land in libGL's stubs).
marionette_add_layer(headless
  demo.cpp
  offscreen.cpp
  osmesa_context.cpp
  record_command.cpp
  render_command.cpp
)
# osmesa.h only: the library itself is not linked
target_include_directories(marionette_headless SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
# the bundled demo scripts (record --demo NAME), when not found beside the executable
target_compile_definitions(marionette_headless PRIVATE MARIONETTE_DEMOS_DIR="${PROJECT_SOURCE_DIR}/demos")
target_link_libraries(marionette_headless PRIVATE marionette_glad PkgConfig::IMGUI ${CMAKE_DL_LIBS})
