# view: the orbit camera, rays and boxes, picking on the links and on the skin. Pure math, no GL.
marionette_add_layer(view
  camera.cpp
  picking.cpp
  skin_picking.cpp
)
