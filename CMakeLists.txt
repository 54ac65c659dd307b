cmake_minimum_required(VERSION 3.22)
project(marionette VERSION 0.1.0 LANGUAGES C CXX)

# Layers, one folder and one library each, the arrows between them in cmake/layers.cmake (read by
# the build and by the layering test): numerics <- kinematics <- motion, formats, view <- session;
# media beside; render (GL) <- ui <- app (GLFW), headless (OSMesa); commandline <- cli on top.
# A tool or test that needs only kinematics links marionette_kinematics alone.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(MARIONETTE_WERROR "Treat compiler warnings as errors" OFF)
option(MARIONETTE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MARIONETTE_TESTS "Build the tests" ON)
option(MARIONETTE_BENCH "Build the benchmarks in bench/ (needs Google Benchmark and Orocos KDL)" OFF)

include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)
include(cmake/Fuzz.cmake)
include(cmake/layers.cmake)

find_package(glm QUIET)
if(NOT glm_FOUND)
  find_path(GLM_INCLUDE_DIR glm/glm.hpp)
  if(NOT GLM_INCLUDE_DIR)
    message(FATAL_ERROR "GLM not found: install the Debian package libglm-dev")
  endif()
  add_library(glm::glm INTERFACE IMPORTED)
  set_target_properties(glm::glm PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${GLM_INCLUDE_DIR}")
endif()

# the layers without GL, lowest first
foreach(_layer numerics kinematics motion formats view media session commandline)
  add_subdirectory(src/${_layer})
endforeach()
# the graphics layers, each built when its libraries are there (cmake/Graphics.cmake says which)
include(cmake/Graphics.cmake)
if(MARIONETTE_HAVE_RENDER)
  add_subdirectory(src/render)
  add_subdirectory(src/ui)
endif()
if(MARIONETTE_HAVE_HEADLESS)
  add_subdirectory(src/headless)
endif()
if(MARIONETTE_HAVE_WINDOW)
  add_subdirectory(src/app)
endif()
add_subdirectory(src/cli)

if(MARIONETTE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(MARIONETTE_BENCH)
  add_subdirectory(bench)
endif()

# libFuzzer targets (clang only; cmake/Fuzz.cmake)
if(MARIONETTE_FUZZ)
  add_subdirectory(fuzz)
endif()
