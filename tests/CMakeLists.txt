# Tests mirror the sources: tests/core/X_test.cpp tests src/core/X.cpp, tests/cli the commands.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(marionette_test_support STATIC
  support/json_reader.cpp
  support/run_command.cpp
  support/test_models.cpp
)
target_include_directories(marionette_test_support PUBLIC support)
target_compile_definitions(marionette_test_support PUBLIC
  MARIONETTE_EXE="$<TARGET_FILE:marionette>"
  MARIONETTE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  MARIONETTE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(marionette_test_support PUBLIC marionette_core GTest::gtest PRIVATE marionette_warnings)

# marionette_add_test(NAME SOURCES... [LIBS ...]): one test binary, its cases discovered by CTest
function(marionette_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE marionette_test_support GTest::gtest_main marionette_warnings ${T_LIBS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
endfunction()

marionette_add_test(core_tests LABELS core SOURCES
  core/dls_test.cpp
  core/file_io_test.cpp
  core/forward_kinematics_test.cpp
  core/jacobian_test.cpp
  core/linalg_test.cpp
  core/math_test.cpp
  core/model_file_test.cpp
  core/skeleton_test.cpp
  core/text_test.cpp
)
# its own binary: it replaces the global operator new to count allocations
marionette_add_test(dls_alloc_test LABELS core SOURCES core/dls_alloc_test.cpp)

marionette_add_test(cli_tests LABELS cli SOURCES
  cli/fk_command_test.cpp
  cli/solve_command_test.cpp
)
add_dependencies(cli_tests marionette)

# formatting is part of the suite, so CI checks it
find_program(CLANG_FORMAT_EXE NAMES clang-format clang-format-14)
if(CLANG_FORMAT_EXE)
  add_test(NAME clang_format
    COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${CLANG_FORMAT_EXE} -DROOT=${PROJECT_SOURCE_DIR}
            -P ${PROJECT_SOURCE_DIR}/cmake/CheckFormat.cmake)
  set_tests_properties(clang_format PROPERTIES LABELS format)
else()
  message(STATUS "marionette: clang-format not found, the formatting test is skipped (apt-get install clang-format)")
endif()
