# cli: the subcommands that need no GL (fk, solve, compare, ...), as a library so tests and
# fuzzers can call them, and `marionette`, the executable that joins them with the window (app)
# and the offscreen renderer (headless) when those were built.
marionette_add_layer(cli
  batch_problem.cpp
  batch_solve.cpp
  chain.cpp
  compare_command.cpp
  damping_study_command.cpp
  export_bvh_command.cpp
  export_gltf_command.cpp
  fk_command.cpp
  ik_protocol_command.cpp
  solve_command.cpp
  solve_settings.cpp
  target_paths.cpp
)

add_executable(marionette main.cpp)
target_link_libraries(marionette PRIVATE marionette_cli marionette_commandline marionette_warnings)
set_target_properties(marionette PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# the window and the headless renderer register their commands when they were built
# (cmake/Graphics.cmake)
if(TARGET marionette_app)
  target_link_libraries(marionette PRIVATE marionette_app)
  target_compile_definitions(marionette PRIVATE MARIONETTE_HAVE_WINDOW)
endif()
if(TARGET marionette_headless)
  target_link_libraries(marionette PRIVATE marionette_headless)
  target_compile_definitions(marionette PRIVATE MARIONETTE_HAVE_HEADLESS)
endif()
