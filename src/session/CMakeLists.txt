# session: the posing session (everything the window does, without a window) as a façade over its
# parts (the character, the mouse gestures, the pins, the animator, the clip files, balance,
# walking, recording, the status line, the state JSON), the character's framing, demo scripts and
# their runner, the glTF export of what the session shows.
marionette_add_layer(session
  animator.cpp
  balance_control.cpp
  character.cpp
  clip_files.cpp
  demo_runner.cpp
  demo_script.cpp
  framing.cpp
  gltf_session_export.cpp
  joint_drag.cpp
  grounding.cpp
  modes.cpp
  mouse_gestures.cpp
  pin_kinds.cpp
  pins.cpp
  posing_session.cpp
  recording_control.cpp
  session_state.cpp
  status_line.cpp
  walk_control.cpp
)
