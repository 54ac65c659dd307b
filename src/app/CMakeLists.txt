# marionette_app: the GLFW posing window (context, input, main loop) and the 'window' command.
# Links GLFW and glad, never libGL: GLFW loads libGL by itself at run time.
add_library(marionette_app STATIC
  frame_schedule.cpp
  frame_stats.cpp
  glfw_window.cpp
  window_command.cpp
)
target_include_directories(marionette_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(marionette_app
  PUBLIC marionette_render marionette_cli PkgConfig::GLFW
  PRIVATE marionette_warnings)
