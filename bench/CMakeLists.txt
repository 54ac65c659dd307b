# marionette_bench: Marionette against Orocos KDL (required) and Pinocchio (when installed by
# bench/install_pinocchio.sh), timed in one process with Google Benchmark. Built when
# MARIONETTE_BENCH is on (./dev bench).
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

# Pinocchio's C++ headers come from the `pin` wheel in a venv under the build folder
set(MARIONETTE_PINOCCHIO_PREFIX "" CACHE PATH "cmeel.prefix of a venv with the `pin` wheel")
if(NOT MARIONETTE_PINOCCHIO_PREFIX)
  file(GLOB _pin_prefix "${CMAKE_BINARY_DIR}/pinocchio-venv/lib/python3*/site-packages/cmeel.prefix")
  if(_pin_prefix)
    list(GET _pin_prefix 0 _pin_prefix)
    set(MARIONETTE_PINOCCHIO_PREFIX "${_pin_prefix}" CACHE PATH "" FORCE)
  endif()
endif()

add_executable(marionette_bench
  bench_chains.cpp
  bench_main.cpp
  kdl_peer.cpp
  ours_peer.cpp
)
if(MARIONETTE_PINOCCHIO_PREFIX AND EXISTS "${MARIONETTE_PINOCCHIO_PREFIX}/include/pinocchio")
  message(STATUS "marionette: benchmarking against Pinocchio from ${MARIONETTE_PINOCCHIO_PREFIX}")
  target_sources(marionette_bench PRIVATE pinocchio_peer.cpp)
  file(GLOB _pin_dist "${MARIONETTE_PINOCCHIO_PREFIX}/../pin-*.dist-info")
  if(_pin_dist)
    list(GET _pin_dist 0 _pin_dist)
    string(REGEX REPLACE ".*/pin-([^/]*)\\.dist-info$" "\\1" _pin_version "${_pin_dist}")
    target_compile_definitions(marionette_bench PRIVATE MARIONETTE_PINOCCHIO_VERSION="${_pin_version}")
  endif()
  target_include_directories(marionette_bench SYSTEM PRIVATE "${MARIONETTE_PINOCCHIO_PREFIX}/include")
  # header-only use of Pinocchio needs Boost.MPL/Fusion limits raised (PLATFORM.md)
  target_compile_definitions(marionette_bench PRIVATE BOOST_MPL_LIMIT_LIST_SIZE=30
    BOOST_MPL_LIMIT_VECTOR_SIZE=30 BOOST_MPL_CFG_NO_PREPROCESSED_HEADERS BOOST_FUSION_INVOKE_MAX_ARITY=12)
else()
  message(STATUS "marionette: Pinocchio not found, its benchmark columns are skipped (run bench/install_pinocchio.sh)")
  target_sources(marionette_bench PRIVATE pinocchio_absent.cpp)
endif()

target_include_directories(marionette_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(marionette_bench PRIVATE marionette_kinematics marionette_formats
  marionette_numerics benchmark::benchmark ${orocos_kdl_LIBRARIES}
  Eigen3::Eigen marionette_warnings)
target_compile_definitions(marionette_bench PRIVATE MARIONETTE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  # Debian's KDL is built for baseline x86-64 (16-byte Eigen alignment); match it (PLATFORM.md)
  EIGEN_MAX_ALIGN_BYTES=16)
target_compile_options(marionette_bench PRIVATE -fvisibility=hidden -fvisibility-inlines-hidden)
set_target_properties(marionette_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# CI runs the benchmarks only as a smoke test: the cross-checks, then one iteration of each
if(MARIONETTE_TESTS)
  add_test(NAME bench_smoke
    COMMAND marionette_bench --benchmark_min_time=0 --benchmark_repetitions=1)
  set_tests_properties(bench_smoke PROPERTIES LABELS bench TIMEOUT 300)
endif()

# marionette_frame_bench: the window's whole frame (IK + draw at 800x600 on llvmpipe), headless
if(TARGET marionette_headless)
  add_executable(marionette_frame_bench frame_bench.cpp)
  target_link_libraries(marionette_frame_bench PRIVATE marionette_headless marionette_render
    marionette_ui marionette_session marionette_formats benchmark::benchmark
    marionette_warnings)
  # a 114k-triangle meshed robot for the whole-frame table and the load time (5.4 MB of meshes)
  find_package(Python3 COMPONENTS Interpreter)
  set(_bench_models ${CMAKE_BINARY_DIR}/bench-models)
  if(Python3_Interpreter_FOUND)
    add_custom_command(OUTPUT ${_bench_models}/meshed_arm_100k.urdf
      COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/make_meshed_arm.py --segments 92
              --name meshed_arm_100k --out-dir ${_bench_models}
      DEPENDS ${PROJECT_SOURCE_DIR}/scripts/make_meshed_arm.py ${PROJECT_SOURCE_DIR}/models/panda_like.urdf
      COMMENT "writing the 114k-triangle meshed robot for the frame benchmark")
    add_custom_target(bench_models DEPENDS ${_bench_models}/meshed_arm_100k.urdf)
    add_dependencies(marionette_frame_bench bench_models)
  endif()
  target_compile_definitions(marionette_frame_bench PRIVATE
    MARIONETTE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models" MARIONETTE_BENCH_MODELS_DIR="${_bench_models}")
  set_target_properties(marionette_frame_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  if(MARIONETTE_TESTS)
    add_test(NAME frame_bench_smoke COMMAND marionette_frame_bench --benchmark_min_time=0
      --benchmark_repetitions=1 --benchmark_filter=frame/arm2)
    # Mesa keeps allocations to exit: LeakSanitizer leaves those libraries out (tests/lsan.supp)
    set_tests_properties(frame_bench_smoke PROPERTIES LABELS bench TIMEOUT 300
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
  endif()
endif()
