# view: the orbit camera, rays and boxes, picking on the links and on the skin, the joints' rings
# and limit marks. Pure math, no GL.
marionette_add_layer(view
  camera.cpp
  joint_gizmo.cpp
  picking.cpp
  skin_picking.cpp
)
