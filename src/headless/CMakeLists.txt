# marionette_headless: the OSMesa context, offscreen frames, and the 'render' and 'demo' commands.
# Links OSMesa and glad, never libGL (with both, GL calls can land in libGL's stubs).
add_library(marionette_headless STATIC
  demo.cpp
  offscreen.cpp
  osmesa_context.cpp
  render_command.cpp
)
target_include_directories(marionette_headless PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(marionette_headless
  PUBLIC marionette_render marionette_cli PkgConfig::OSMESA
  PRIVATE marionette_warnings)
