# session: the posing session (everything the window does, without a window), the character's
# framing, demo scripts and their runner.
marionette_add_layer(session
  demo_runner.cpp
  demo_script.cpp
  framing.cpp
  modes.cpp
  posing_session.cpp
)
