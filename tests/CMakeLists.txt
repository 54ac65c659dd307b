# Tests mirror the sources, a folder per layer: tests/LAYER/X_test.cpp tests src/LAYER/X.cpp. A
# layer's tests include that layer and those it may use (cmake/layers.cmake), and tests/support.
find_package(GTest REQUIRED)
include(GoogleTest)
# independent references: JSON parsed by nlohmann/json, matrices checked against Eigen (Debian
# nlohmann-json3-dev, libeigen3-dev; ./dev test installs both)
find_package(nlohmann_json 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(marionette_test_support STATIC
  support/environment_skip.cpp
  support/json.cpp
  support/run_command.cpp
  support/test_models.cpp
)
target_include_directories(marionette_test_support PUBLIC support)
target_compile_definitions(marionette_test_support PUBLIC
  MARIONETTE_EXE="$<TARGET_FILE:marionette>"
  MARIONETTE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  MARIONETTE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(marionette_test_support PUBLIC marionette_formats marionette_kinematics
  marionette_numerics GTest::gtest nlohmann_json::nlohmann_json PRIVATE marionette_warnings)

# marionette_add_test(NAME SOURCES... [LIBS ...]): one test binary, its cases discovered by CTest
function(marionette_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE marionette_test_support GTest::gtest_main marionette_warnings ${T_LIBS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
endfunction()

# the layering: includes against cmake/layers.cmake, the drawings in README.md and report.md
marionette_add_test(architecture_tests LABELS architecture SOURCES
  architecture/layering.cpp
  architecture/layering_test.cpp
)
target_compile_definitions(architecture_tests PRIVATE MARIONETTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/cmake/layers.cmake)

marionette_add_test(numerics_tests LABELS numerics LIBS marionette_numerics Eigen3::Eigen SOURCES
  numerics/linalg_test.cpp
  numerics/math_test.cpp
  numerics/svd_test.cpp
)
marionette_add_test(kinematics_tests LABELS kinematics LIBS marionette_kinematics SOURCES
  kinematics/balance_test.cpp
  kinematics/dls_priority_test.cpp
  kinematics/dls_test.cpp
  kinematics/end_effectors_test.cpp
  kinematics/forward_kinematics_test.cpp
  kinematics/held_dof_test.cpp
  kinematics/jacobian_test.cpp
  kinematics/limit_locking_test.cpp
  kinematics/mirror_test.cpp
  kinematics/skeleton_test.cpp
  kinematics/solvers_test.cpp
)
target_include_directories(kinematics_tests PRIVATE ${MARIONETTE_KINEMATICS_PRIVATE_DIR})
# one DLS step's linear algebra against dense Eigen solves (Eigen: libeigen3-dev, in ./dev's test
# packages); without Eigen the test is a failing stub that says what is missing
find_package(Eigen3 3.3 NO_MODULE QUIET)
if(TARGET Eigen3::Eigen)
  marionette_add_test(dls_system_test LABELS kinematics LIBS marionette_kinematics Eigen3::Eigen
    SOURCES kinematics/dls_system_test.cpp)
  target_include_directories(dls_system_test PRIVATE ${MARIONETTE_KINEMATICS_PRIVATE_DIR})
else()
  message(STATUS "Eigen3 not found: dls_system_test fails until libeigen3-dev is installed")
  add_test(NAME DlsSystem.NeedsEigen COMMAND ${CMAKE_COMMAND} -E echo
    "dls_system_test needs Eigen3 (apt-get install libeigen3-dev)")
  set_tests_properties(DlsSystem.NeedsEigen PROPERTIES WILL_FAIL TRUE LABELS kinematics)
endif()
# its own binary: it replaces the global operator new to count allocations
marionette_add_test(dls_alloc_test LABELS kinematics LIBS marionette_kinematics SOURCES
  kinematics/dls_alloc_test.cpp)
marionette_add_test(motion_tests LABELS motion LIBS marionette_motion SOURCES
  motion/clip_test.cpp
  motion/skin_test.cpp
  motion/walk_test.cpp
)
marionette_add_test(formats_tests LABELS formats LIBS marionette_formats SOURCES
  formats/bone_geometry_test.cpp
  formats/bvh_errors_test.cpp
  formats/bvh_test.cpp
  formats/character_import_test.cpp
  formats/clip_file_test.cpp
  formats/file_io_test.cpp
  formats/gltf_export_test.cpp
  formats/mesh_import_test.cpp
  formats/mesh_paths_test.cpp
  formats/json_reader_test.cpp
  formats/json_writer_test.cpp
  formats/model_file_test.cpp
  formats/model_list_test.cpp
  formats/model_test.cpp
  formats/models_test.cpp
  formats/text_test.cpp
  formats/urdf_import_test.cpp
  formats/urdf_meshes_test.cpp
)
# the character tests compute their reference straight from assimp's scene; the URDF mesh tests
# run tests/tools/urdf_fk.py
find_package(assimp REQUIRED CONFIG)
target_link_libraries(formats_tests PRIVATE assimp::assimp)
target_compile_definitions(formats_tests PRIVATE MARIONETTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# the camera and picking, without a GL context
marionette_add_test(view_tests LABELS view LIBS marionette_view SOURCES
  view/camera_test.cpp
  view/joint_gizmo_test.cpp
  view/picking_test.cpp
  view/skin_picking_test.cpp
)
# the posing window's logic without a window, demo scripts (parser and runner, no GL)
marionette_add_test(session_tests LABELS session LIBS marionette_session SOURCES
  session/animator_test.cpp
  session/clip_files_test.cpp
  session/demo_runner_test.cpp
  session/demo_script_test.cpp
  session/framing_test.cpp
  session/joint_drag_test.cpp
  session/mouse_gestures_test.cpp
  session/own_mesh_session_test.cpp
  session/pins_test.cpp
  session/posing_session_animator_test.cpp
  session/posing_session_holds_test.cpp
  session/posing_session_skin_test.cpp
  session/posing_session_test.cpp
  session/posing_session_view_test.cpp
)
target_compile_definitions(session_tests PRIVATE MARIONETTE_DEMOS_DIR="${PROJECT_SOURCE_DIR}/demos")
# PNG files, the chart rasteriser and the ffmpeg video encoder
marionette_add_test(media_tests LABELS media LIBS marionette_media SOURCES
  media/image_test.cpp
  media/plot_test.cpp
  media/video_encoder_test.cpp
)

marionette_add_test(cli_tests LABELS cli LIBS marionette_cli SOURCES
  cli/batch_solve_test.cpp
  cli/chain_options_test.cpp
  cli/compare_command_test.cpp
  cli/damping_study_command_test.cpp
  cli/export_bvh_command_test.cpp
  cli/export_gltf_command_test.cpp
  cli/fk_command_test.cpp
  cli/solve_command_test.cpp
  cli/solve_solver_test.cpp
  cli/urdf_link_frames_test.cpp
)
add_dependencies(cli_tests marionette)
target_compile_definitions(cli_tests PRIVATE MARIONETTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# glTF files checked by tools installed at pinned versions into the build folder by
# tests/tools/install_test_tools.sh (the Khronos validator from npm, pygltflib + numpy from PyPI),
# run first as a fixture; without them these tests skip, and fail under CI=true.
set(MARIONETTE_TEST_TOOLS_DIR ${CMAKE_BINARY_DIR}/test-tools)
add_test(NAME test_tools.install
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/install_test_tools.sh ${MARIONETTE_TEST_TOOLS_DIR})
set_tests_properties(test_tools.install PROPERTIES FIXTURES_SETUP gltf_tools LABELS cli TIMEOUT 600)
add_executable(gltf_tools_tests cli/gltf_tools_test.cpp)
target_link_libraries(gltf_tools_tests PRIVATE marionette_test_support GTest::gtest_main
  marionette_formats marionette_kinematics marionette_warnings)
target_compile_definitions(gltf_tools_tests PRIVATE MARIONETTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MARIONETTE_TEST_TOOLS_DIR="${MARIONETTE_TEST_TOOLS_DIR}")
gtest_discover_tests(gltf_tools_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS cli FIXTURES_REQUIRED gltf_tools TIMEOUT 600)
add_dependencies(gltf_tools_tests marionette)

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
  # the primitive meshes (no context needed); mesh.hpp is the layer's own private header
  marionette_add_gl_test(render_tests LABELS render LIBS marionette_render SOURCES
    render/mesh_test.cpp
  )
  target_include_directories(render_tests PRIVATE ${MARIONETTE_RENDER_PRIVATE_DIR})
endif()
if(TARGET marionette_ui)
  # what the panel says, without a context (the pins line)
  marionette_add_test(ui_tests LABELS ui LIBS marionette_ui marionette_session SOURCES
    ui/pin_status_test.cpp
  )
endif()
if(TARGET marionette_headless)
  marionette_add_gl_test(headless_tests LABELS render LIBS marionette_headless marionette_render
    marionette_ui marionette_session marionette_view marionette_media SOURCES
    headless/golden_test.cpp
    headless/mesh_render_test.cpp
    headless/record_command_test.cpp
    headless/render_command_test.cpp
    headless/renderer_test.cpp
  )
  target_include_directories(headless_tests PRIVATE ${MARIONETTE_RENDER_PRIVATE_DIR})
  # the skin's shader against the CPU reference: its own process, its own OSMesa context
  marionette_add_gl_test(skin_gpu_tests LABELS render LIBS marionette_headless marionette_render
    marionette_session marionette_motion SOURCES headless/skin_gpu_test.cpp)
  target_include_directories(skin_gpu_tests PRIVATE ${MARIONETTE_RENDER_PRIVATE_DIR})
endif()
if(TARGET marionette_app)
  marionette_add_gl_test(app_tests LABELS app LIBS marionette_app SOURCES app/frame_stats_test.cpp
  app/frame_schedule_test.cpp)
  # real windows under Xvfb: one at a time
  marionette_add_gl_test(window_e2e_tests LABELS app LOCK xvfb LIBS marionette_session
    marionette_ui marionette_media marionette_view marionette_motion marionette_kinematics
    SOURCES app/window_assets_e2e_test.cpp app/window_e2e_test.cpp app/window_holds_e2e_test.cpp
    app/window_posing_e2e_test.cpp
    app/window_skin_e2e_test.cpp app/xvfb_driver.cpp)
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
  reliability/bad_command_lines.cpp
  reliability/big_model_test.cpp
  reliability/bad_command_lines_test.cpp
  reliability/bad_inputs.cpp
  reliability/bad_inputs_cli_test.cpp
  reliability/bad_inputs_test.cpp
  reliability/fuzz_regression_test.cpp
  reliability/leak_check_test.cpp
  reliability/saving_commands_test.cpp
  reliability/saving_test.cpp
)
target_link_libraries(reliability_tests PRIVATE marionette_test_support marionette_fuzz_checks
                      marionette_session marionette_media GTest::gtest_main marionette_warnings)
target_compile_definitions(reliability_tests PRIVATE MARIONETTE_FUZZ_DIR="${PROJECT_SOURCE_DIR}/fuzz"
                           $<$<TARGET_EXISTS:marionette_headless>:MARIONETTE_HAVE_HEADLESS>
                           $<$<TARGET_EXISTS:marionette_app>:MARIONETTE_HAVE_WINDOW>)
add_dependencies(reliability_tests marionette)
gtest_discover_tests(reliability_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS reliability
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")

# The solver soak (label soak): MARIONETTE_SOAK_STEPS incremental DLS steps per bundled model, a
# bounded count here (the whole suite stays within minutes under ASan); the full soak is
#   MARIONETTE_SOAK_STEPS=1000000 build-rel/tests/solver_soak_test
set(MARIONETTE_SOAK_STEPS 20000 CACHE STRING "DLS steps per model in the CTest solver soak")
add_executable(solver_soak_test reliability/solver_soak_test.cpp)
target_link_libraries(solver_soak_test PRIVATE marionette_test_support marionette_kinematics
                      GTest::gtest_main marionette_warnings)
gtest_discover_tests(solver_soak_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS soak
  ENVIRONMENT "MARIONETTE_SOAK_STEPS=${MARIONETTE_SOAK_STEPS}")
