# formats: text helpers, the JSON writer, file I/O, the Model, and every file Marionette reads or
# writes about a character: .model, model lists, URDF, BVH, .clip, and the bone geometry importers
# give the links.
marionette_add_layer(formats
  bone_geometry.cpp
  bvh_export.cpp
  bvh_import.cpp
  clip_file.cpp
  file_io.cpp
  interrupt_cleanup.cpp
  json_reader.cpp
  json_writer.cpp
  model.cpp
  model_file.cpp
  model_file_animation.cpp
  model_file_joints.cpp
  model_file_lines.cpp
  model_file_shapes.cpp
  model_file_writer.cpp
  model_list.cpp
  text.cpp
  urdf_attributes.cpp
  urdf_frames.cpp
  urdf_import.cpp
  urdf_joints.cpp
  urdf_links.cpp
  urdf_tree.cpp
)

# URDF import parses XML with tinyxml2 (Debian: libtinyxml2-dev)
find_package(tinyxml2 QUIET CONFIG)
if(TARGET tinyxml2::tinyxml2)
  target_link_libraries(marionette_formats PRIVATE tinyxml2::tinyxml2)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
  target_link_libraries(marionette_formats PRIVATE PkgConfig::TINYXML2)
endif()
