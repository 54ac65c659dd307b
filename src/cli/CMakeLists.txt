# marionette_cli: the subcommands, as a library so tests and fuzzers can call them; `marionette`
# is the executable.
add_library(marionette_cli STATIC
  cli_values.cpp
  fk_command.cpp
  options.cpp
  solve_command.cpp
)
target_include_directories(marionette_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(marionette_cli PRIVATE MARIONETTE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_link_libraries(marionette_cli PUBLIC marionette_core PRIVATE marionette_warnings)

add_executable(marionette main.cpp)
target_link_libraries(marionette PRIVATE marionette_cli marionette_warnings)
set_target_properties(marionette PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
