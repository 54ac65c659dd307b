# marionette_core: kinematics, solvers, animation and file formats. No OpenGL, no GLFW.
add_library(marionette_core STATIC
  balance.cpp
  bone_geometry.cpp
  bvh_export.cpp
  bvh_import.cpp
  camera.cpp
  clip.cpp
  clip_file.cpp
  constraints.cpp
  demo_runner.cpp
  demo_script.cpp
  dls.cpp
  end_effectors.cpp
  file_io.cpp
  forward_kinematics.cpp
  json_writer.cpp
  jacobian.cpp
  linalg.cpp
  math.cpp
  model.cpp
  model_file.cpp
  model_list.cpp
  picking.cpp
  posing_session.cpp
  skeleton.cpp
  skin.cpp
  skin_deform.cpp
  solvers/ccd.cpp
  solvers/dls_solver.cpp
  solvers/fabrik.cpp
  solvers/jacobian_method.cpp
  solvers/pinv.cpp
  solvers/point_moves.cpp
  solvers/sdls.cpp
  solvers/solver.cpp
  solvers/transpose.cpp
  svd.cpp
  text.cpp
  urdf_import.cpp
  video_encoder.cpp
  walk.cpp
)
target_include_directories(marionette_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(marionette_core PUBLIC glm::glm PRIVATE marionette_warnings)

# URDF import parses XML with tinyxml2 (Debian: libtinyxml2-dev)
find_package(tinyxml2 QUIET CONFIG)
if(TARGET tinyxml2::tinyxml2)
  target_link_libraries(marionette_core PRIVATE tinyxml2::tinyxml2)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
  target_link_libraries(marionette_core PRIVATE PkgConfig::TINYXML2)
endif()
