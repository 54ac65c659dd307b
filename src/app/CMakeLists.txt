# app: the GLFW posing window (context, input, the recorder, main loop) and the 'window' command.
# Links GLFW and glad, never libGL: GLFW loads libGL by itself at run time.
marionette_add_layer(app
  frame_schedule.cpp
  frame_stats.cpp
  glfw_window.cpp
  window_command.cpp
  window_input.cpp
  window_recorder.cpp
)
target_link_libraries(marionette_app PRIVATE PkgConfig::GLFW marionette_glad PkgConfig::IMGUI)
