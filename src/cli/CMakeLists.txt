# marionette_cli: the subcommands, as a library so tests and fuzzers can call them; `marionette`
# is the executable.
add_library(marionette_cli STATIC
  cli_values.cpp
  compare_command.cpp
  damping_study_command.cpp
  export_bvh_command.cpp
  fk_command.cpp
  ik_protocol_command.cpp
  options.cpp
  plot.cpp
  session_args.cpp
  solve_command.cpp
  target_paths.cpp
)
target_include_directories(marionette_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# compare's PNG: stb_image_write and stb_easy_font (Debian: libstb-dev); without them it writes
# the CSV only and says so
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb)
if(STB_INCLUDE_DIR AND EXISTS "${STB_INCLUDE_DIR}/stb_easy_font.h")
  target_include_directories(marionette_cli SYSTEM PRIVATE ${STB_INCLUDE_DIR})
  target_compile_definitions(marionette_cli PRIVATE MARIONETTE_HAVE_STB)
else()
  message(STATUS "marionette: stb not found, 'marionette compare' writes no PNG (apt-get install libstb-dev)")
endif()
target_compile_definitions(marionette_cli PRIVATE MARIONETTE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_link_libraries(marionette_cli PUBLIC marionette_core PRIVATE marionette_warnings)

add_executable(marionette main.cpp)
target_link_libraries(marionette PRIVATE marionette_cli marionette_warnings)
set_target_properties(marionette PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# the window and the headless renderer register their commands when they were built
# (cmake/Graphics.cmake); marionette_cli itself needs only the core
if(TARGET marionette_app)
  target_link_libraries(marionette PRIVATE marionette_app)
  target_compile_definitions(marionette PRIVATE MARIONETTE_HAVE_WINDOW)
endif()
if(TARGET marionette_headless)
  target_link_libraries(marionette PRIVATE marionette_headless)
  target_compile_definitions(marionette PRIVATE MARIONETTE_HAVE_HEADLESS)
endif()
