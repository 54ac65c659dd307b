# formats: text helpers, the JSON writer, file I/O, the Model, and every file Marionette reads or
# writes about a character: .model, model lists, URDF (and its mesh files), BVH, .clip, skinned
# characters (glTF, FBX, Collada, DirectX), glTF export, and the bone geometry importers give the
# links.
marionette_add_layer(formats
  assimp_support.cpp
  bone_geometry.cpp
  bvh_euler.cpp
  bvh_export.cpp
  bvh_import.cpp
  character_animation.cpp
  character_import.cpp
  character_skin.cpp
  clip_file.cpp
  file_io.cpp
  gltf_container.cpp
  gltf_export.cpp
  interrupt_cleanup.cpp
  json_reader.cpp
  json_writer.cpp
  link_frames.cpp
  mesh_import.cpp
  mesh_paths.cpp
  model.cpp
  model_file.cpp
  model_file_animation.cpp
  model_file_joints.cpp
  model_file_lines.cpp
  model_file_shapes.cpp
  model_file_writer.cpp
  model_list.cpp
  shape_mesh.cpp
  text.cpp
  urdf_attributes.cpp
  urdf_frames.cpp
  urdf_import.cpp
  urdf_joints.cpp
  urdf_links.cpp
  urdf_meshes.cpp
  urdf_tree.cpp
)

# meshes and skinned characters are read with assimp (Debian: libassimp-dev)
find_package(assimp REQUIRED CONFIG)
target_link_libraries(marionette_formats PRIVATE assimp::assimp)

# URDF import parses XML with tinyxml2 (Debian: libtinyxml2-dev)
find_package(tinyxml2 QUIET CONFIG)
if(TARGET tinyxml2::tinyxml2)
  target_link_libraries(marionette_formats PRIVATE tinyxml2::tinyxml2)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
  target_link_libraries(marionette_formats PRIVATE PkgConfig::TINYXML2)
endif()
