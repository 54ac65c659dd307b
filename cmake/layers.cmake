# The layers of Marionette and the arrows between them: the one table both the build and the
# layering test (tests/architecture/layering_test.cpp) read. A layer is a folder under src/ and
# include/marionette/, and one static library, marionette_<layer>, that links PRIVATE to exactly
# the layers listed after it here: the layers below it whose headers it includes. Tests of a layer
# may include that layer and those it may use. Order: lowest first.
#
# layer        may use
set(MARIONETTE_LAYER_TABLE
  "numerics    :"
  "kinematics  : numerics"
  "motion      : kinematics numerics"
  "formats     : motion kinematics numerics"
  "view        : motion kinematics numerics"
  "media       : formats numerics"
  "session     : view formats motion kinematics numerics"
  "render      : media view motion kinematics numerics"
  "ui          : render session view kinematics"
  "commandline : session formats kinematics numerics"
  "app         : commandline ui render session media view formats numerics"
  "headless    : commandline ui render session media formats motion numerics"
  "cli         : commandline session media formats kinematics numerics"
)

# MARIONETTE_LAYERS (the names, in order) and MARIONETTE_USES_<layer> (what each may use).
set(MARIONETTE_LAYERS "")
foreach(_row IN LISTS MARIONETTE_LAYER_TABLE)
  string(REGEX MATCH "^([a-z]+) *:(.*)$" _ "${_row}")
  set(_layer ${CMAKE_MATCH_1})
  string(STRIP "${CMAKE_MATCH_2}" _uses)
  separate_arguments(_uses UNIX_COMMAND "${_uses}")
  list(APPEND MARIONETTE_LAYERS ${_layer})
  set(MARIONETTE_USES_${_layer} ${_uses})
endforeach()

# marionette_add_layer(NAME SOURCES...): the layer's library, linked PRIVATE to the layers the
# table lets it use (each must already exist), with include/ as its public include directory.
function(marionette_add_layer name)
  if(NOT name IN_LIST MARIONETTE_LAYERS)
    message(FATAL_ERROR "marionette_add_layer: '${name}' is not in cmake/layers.cmake")
  endif()
  add_library(marionette_${name} STATIC ${ARGN})
  target_include_directories(marionette_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(marionette_${name} PUBLIC glm::glm PRIVATE marionette_warnings)
  foreach(_below IN LISTS MARIONETTE_USES_${name})
    target_link_libraries(marionette_${name} PRIVATE marionette_${_below})
  endforeach()
endfunction()
