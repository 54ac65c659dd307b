# render: OpenGL 3.3 core drawing of a scene description (poses, shapes, markers, skin), and Dear
# ImGui's draw data. No GLFW, no OSMesa, no session: app and headless make a context current, build
# a Scene and call it.

# the shaders, embedded at build time (see shader_sources.hpp for why)
file(GLOB marionette_shader_files CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag
  ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${marionette_shader_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding shaders/"
  VERBATIM)

# Dear ImGui's OpenGL 3 backend, built against glad; third-party code, so without our warnings
add_library(marionette_imgui_gl STATIC imgui_opengl3_backend.cpp)
target_compile_definitions(marionette_imgui_gl PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM
  IMGUI_OPENGL3_BACKEND_SOURCE="${MARIONETTE_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp")
target_include_directories(marionette_imgui_gl PRIVATE ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(marionette_imgui_gl PUBLIC marionette_glad PkgConfig::IMGUI)

marionette_add_layer(render
  character_pass.cpp
  composite_pass.cpp
  environment_pass.cpp
  framebuffer.cpp
  gl.cpp
  imgui_setup.cpp
  mesh.cpp
  overlay_pass.cpp
  render_targets.cpp
  renderer.cpp
  shader.cpp
  shadow_pass.cpp
  shape_batch.cpp
  skin_gpu.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp
)
# the private headers (gl.hpp, mesh.hpp, ...) are this folder's; tests of the layer reach them
# through MARIONETTE_RENDER_PRIVATE_DIR
target_include_directories(marionette_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  PUBLIC ${IMGUI_INCLUDEDIR}/backends)
set(MARIONETTE_RENDER_PRIVATE_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")
# GL errors are checked (GL_CHECK, KHR_debug) in Debug and RelWithDebInfo builds
target_compile_definitions(marionette_render PUBLIC
  $<$<CONFIG:Debug,RelWithDebInfo>:MARIONETTE_GL_CHECK>)
target_link_libraries(marionette_render
  PUBLIC marionette_glad marionette_imgui_gl PkgConfig::IMGUI)
