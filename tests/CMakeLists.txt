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
  core/bone_geometry_test.cpp
  core/balance_test.cpp
  core/dls_test.cpp
  core/end_effectors_test.cpp
  core/file_io_test.cpp
  core/forward_kinematics_test.cpp
  core/jacobian_test.cpp
  core/linalg_test.cpp
  core/math_test.cpp
  core/model_file_test.cpp
  core/models_test.cpp
  core/skeleton_test.cpp
  core/solvers_test.cpp
  core/svd_test.cpp
  core/text_test.cpp
  core/walk_test.cpp
  core/urdf_import_test.cpp
)
# the camera, picking and the posing window's logic, all without a GL context
marionette_add_test(core_view_tests LABELS core SOURCES
  core/camera_test.cpp
  core/model_list_test.cpp
  core/picking_test.cpp
  core/posing_session_animator_test.cpp
  core/posing_session_test.cpp
  core/posing_session_skin_test.cpp
  core/skin_test.cpp
)
# keyframe clips, their files, and BVH import / export
marionette_add_test(core_animation_tests LABELS core SOURCES
  core/bvh_test.cpp
  core/clip_file_test.cpp
  core/clip_test.cpp
)
# demo scripts (parser and runner, no GL) and the ffmpeg video encoder
marionette_add_test(core_demo_tests LABELS core SOURCES
  core/demo_runner_test.cpp
  core/demo_script_test.cpp
  core/video_encoder_test.cpp
)
target_compile_definitions(core_demo_tests PRIVATE MARIONETTE_DEMOS_DIR="${PROJECT_SOURCE_DIR}/demos")
# its own binary: it replaces the global operator new to count allocations
marionette_add_test(dls_alloc_test LABELS core SOURCES core/dls_alloc_test.cpp)

marionette_add_test(cli_tests LABELS cli SOURCES
  cli/compare_command_test.cpp
  cli/damping_study_command_test.cpp
  cli/export_bvh_command_test.cpp
  cli/fk_command_test.cpp
  cli/solve_command_test.cpp
  cli/solve_solver_test.cpp
)
add_dependencies(cli_tests marionette)
# compare's chart rasteriser, linked in directly
marionette_add_test(cli_plot_tests LABELS cli SOURCES cli/plot_test.cpp LIBS marionette_cli)

# The graphics layers' tests, when those layers were built (cmake/Graphics.cmake). Mesa, X11 and
# GLFW keep some allocations to process exit: LeakSanitizer is told to ignore those libraries
# (tests/lsan.supp), and still checks Marionette's own code.
function(marionette_add_gl_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS;LOCK" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE marionette_test_support GTest::gtest_main marionette_warnings ${T_LIBS})
  target_compile_definitions(${name} PRIVATE MARIONETTE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                             MARIONETTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(props LABELS "${T_LABELS}"
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
  if(T_LOCK)
    list(APPEND props RESOURCE_LOCK ${T_LOCK})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
  add_dependencies(${name} marionette)
endfunction()
if(TARGET marionette_render)
  marionette_add_gl_test(render_tests LABELS render LIBS marionette_render SOURCES
    render/image_test.cpp
    render/mesh_test.cpp
  )
endif()
if(TARGET marionette_headless)
  marionette_add_gl_test(headless_tests LABELS render LIBS marionette_headless SOURCES
    headless/record_command_test.cpp
    headless/render_command_test.cpp
    render/golden_test.cpp
    render/renderer_test.cpp
  )
  # the skin's shader against the CPU reference: its own process, its own OSMesa context
  marionette_add_gl_test(skin_gpu_tests LABELS render LIBS marionette_headless SOURCES
    render/skin_gpu_test.cpp)
endif()
if(TARGET marionette_app)
  marionette_add_gl_test(app_tests LABELS app LIBS marionette_app SOURCES app/frame_stats_test.cpp
  app/frame_schedule_test.cpp)
  # real windows under Xvfb: one at a time
  marionette_add_gl_test(window_e2e_tests LABELS app LOCK xvfb LIBS marionette_render SOURCES
    app/window_e2e_test.cpp app/window_skin_e2e_test.cpp)
endif()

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

# Reliability (tests/reliability): the bad-input catalogue through the core, a posing session and
# the CLI; the fuzzers' findings replayed (fuzz/fuzz_checks.cpp, built here with any compiler);
# writers that never lose work; LeakSanitizer itself. It runs `marionette render`, hence the Mesa
# suppressions (tests/lsan.supp: third-party libraries only).
marionette_add_fuzz_checks()
add_executable(reliability_tests
  reliability/bad_inputs.cpp
  reliability/bad_inputs_cli_test.cpp
  reliability/bad_inputs_test.cpp
  reliability/fuzz_regression_test.cpp
  reliability/leak_check_test.cpp
  reliability/saving_test.cpp
)
target_link_libraries(reliability_tests PRIVATE marionette_test_support marionette_fuzz_checks
                      GTest::gtest_main marionette_warnings)
target_compile_definitions(reliability_tests PRIVATE MARIONETTE_FUZZ_DIR="${PROJECT_SOURCE_DIR}/fuzz"
                           $<$<TARGET_EXISTS:marionette_headless>:MARIONETTE_HAVE_HEADLESS>)
add_dependencies(reliability_tests marionette)
gtest_discover_tests(reliability_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS reliability
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")

# The solver soak (label soak): MARIONETTE_SOAK_STEPS incremental DLS steps per bundled model, a
# bounded count here (the whole suite stays within minutes under ASan); the full soak is
#   MARIONETTE_SOAK_STEPS=1000000 build-rel/tests/solver_soak_test
set(MARIONETTE_SOAK_STEPS 20000 CACHE STRING "DLS steps per model in the CTest solver soak")
add_executable(solver_soak_test reliability/solver_soak_test.cpp)
target_link_libraries(solver_soak_test PRIVATE marionette_test_support GTest::gtest_main
                      marionette_warnings)
gtest_discover_tests(solver_soak_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS soak
  ENVIRONMENT "MARIONETTE_SOAK_STEPS=${MARIONETTE_SOAK_STEPS}")
