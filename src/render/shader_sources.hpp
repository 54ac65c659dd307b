// The shaders of shaders/, embedded into the executable at build time (cmake/EmbedShaders.cmake).
//
// Embedding, rather than loading the files at run time, means an installed or moved executable
// needs no shader directory, the window and `marionette render` cannot pick up different copies,
// and a shader edit is picked up by the next build (the sources are the step's dependencies).
#pragma once

#include <string_view>

namespace marionette::render {

struct ShaderSource {
  const char* name;  // file name in shaders/, e.g. "mesh.frag"
  const char* text;
};

// The embedded shader of that file name, or nullptr.
const ShaderSource* find_shader_source(std::string_view name);

}  // namespace marionette::render
