# ui: what the posing window shows of a session, shared by the window and `render --ui`: the scene
# handed to the renderer and the Dear ImGui panel.
marionette_add_layer(ui
  panel.cpp
  pin_status.cpp
  scene_of.cpp
)
target_link_libraries(marionette_ui PUBLIC PkgConfig::IMGUI)
