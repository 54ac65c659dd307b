# motion: keyframe clips and their sampling, the walking controller, the skin and its deformation.
marionette_add_layer(motion
  clip.cpp
  skin.cpp
  skin_deform.cpp
  walk.cpp
)
