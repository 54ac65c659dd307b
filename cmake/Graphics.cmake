# The graphics layers and what each needs (all Debian packages; nothing is downloaded):
#   render    glad (python3-glad, run offline), Dear ImGui (libimgui-dev), stb (libstb-dev)
#   headless  render + OSMesa (libosmesa6-dev)
#   app       render + GLFW (libglfw3-dev)
# A missing part turns its layers off with one configure line saying so; the kinematics core and
# the fk / solve commands build regardless.
# Sets MARIONETTE_HAVE_RENDER, MARIONETTE_HAVE_HEADLESS, MARIONETTE_HAVE_WINDOW, and the imported
# targets marionette_glad, PkgConfig::IMGUI, PkgConfig::STB, PkgConfig::OSMESA, PkgConfig::GLFW.
set(MARIONETTE_HAVE_RENDER OFF)
set(MARIONETTE_HAVE_HEADLESS OFF)
set(MARIONETTE_HAVE_WINDOW OFF)
set(MARIONETTE_IMGUI_BACKENDS "/usr/share/doc/libimgui-dev/examples/backends" CACHE PATH
    "Directory of Dear ImGui's backend sources (imgui_impl_opengl3.cpp)")

find_package(PkgConfig QUIET)
find_program(MARIONETTE_GLAD glad)
set(_missing "")
if(NOT PkgConfig_FOUND)
  list(APPEND _missing "pkg-config (apt-get install pkg-config)")
else()
  pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
  pkg_check_modules(STB QUIET IMPORTED_TARGET stb)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
  pkg_check_modules(GLFW QUIET IMPORTED_TARGET glfw3)
  if(NOT IMGUI_FOUND OR NOT EXISTS ${MARIONETTE_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
    list(APPEND _missing "Dear ImGui (apt-get install libimgui-dev)")
  endif()
  if(NOT STB_FOUND)
    list(APPEND _missing "stb (apt-get install libstb-dev)")
  endif()
endif()
if(NOT MARIONETTE_GLAD)
  list(APPEND _missing "glad (apt-get install python3-glad)")
endif()

# glad: generated offline into the build tree at configure time (never committed), GL 3.3 core
# plus KHR_debug for error reports in checked builds
set(_glad_dir ${PROJECT_BINARY_DIR}/glad)
set(_glad_args --quiet --reproducible --api gl:core=3.3 --extensions GL_KHR_debug
               --out-path ${_glad_dir} c)
if(NOT _missing AND (NOT EXISTS ${_glad_dir}/src/gl.c OR NOT MARIONETTE_GLAD_GENERATED STREQUAL
                                                             "${_glad_args}"))
  file(REMOVE_RECURSE ${_glad_dir})
  execute_process(COMMAND ${MARIONETTE_GLAD} ${_glad_args} RESULT_VARIABLE _rc
                  OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
  if(_rc EQUAL 0 AND EXISTS ${_glad_dir}/src/gl.c)
    set(MARIONETTE_GLAD_GENERATED "${_glad_args}" CACHE INTERNAL "glad arguments last generated")
  else()
    string(REGEX REPLACE "\n.*" "" _out "${_out}")
    list(APPEND _missing "a working glad (it failed: ${_out})")
  endif()
endif()

if(_missing)
  list(JOIN _missing ", " _shown)
  message(STATUS "marionette: no window and no 'render' command: missing ${_shown}")
  return()
endif()

add_library(marionette_glad STATIC ${_glad_dir}/src/gl.c)
target_include_directories(marionette_glad SYSTEM PUBLIC ${_glad_dir}/include)
set(MARIONETTE_HAVE_RENDER ON)

if(OSMESA_FOUND)
  set(MARIONETTE_HAVE_HEADLESS ON)
else()
  message(STATUS "marionette: OSMesa not found (apt-get install libosmesa6-dev): no 'render' command and no demo without a display")
endif()
if(GLFW_FOUND)
  set(MARIONETTE_HAVE_WINDOW ON)
else()
  message(STATUS "marionette: GLFW not found (apt-get install libglfw3-dev): no posing window")
endif()
