# marionette_core: kinematics, solvers, animation and file formats. No OpenGL, no GLFW.
add_library(marionette_core STATIC
  constraints.cpp
  dls.cpp
  file_io.cpp
  forward_kinematics.cpp
  json_writer.cpp
  jacobian.cpp
  linalg.cpp
  math.cpp
  model.cpp
  model_file.cpp
  skeleton.cpp
  text.cpp
)
target_include_directories(marionette_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(marionette_core PUBLIC glm::glm PRIVATE marionette_warnings)
