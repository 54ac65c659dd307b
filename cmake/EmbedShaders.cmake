# Embeds every shader of a directory into one C++ source, so the executable carries the shaders it
# was built with (the window and the headless renderer are then sure to use the same ones).
# Usage: cmake -DSHADER_DIR=<dir> -DOUT=<file.cpp> -P EmbedShaders.cmake
file(GLOB files ${SHADER_DIR}/*.vert ${SHADER_DIR}/*.frag ${SHADER_DIR}/*.glsl)
list(SORT files)
set(table "")
set(arrays "")
set(index 0)
foreach(f ${files})
  get_filename_component(name ${f} NAME)
  file(READ ${f} hex HEX)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
  string(APPEND arrays "const char kShader${index}[] = {${bytes}0};\n")
  string(APPEND table "    {\"${name}\", kShader${index}},\n")
  math(EXPR index "${index} + 1")
endforeach()
set(text "// Generated from ${SHADER_DIR} by cmake/EmbedShaders.cmake: do not edit.
#include \"shader_sources.hpp\"

namespace marionette::render {
namespace {

${arrays}
const ShaderSource kSources[] = {
${table}};

}  // namespace

const ShaderSource* find_shader_source(std::string_view name) {
  for (const ShaderSource& s : kSources)
    if (name == s.name) return &s;
  return nullptr;
}

}  // namespace marionette::render
")
# write only when the text changed, so an unchanged shader set does not rebuild
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE ${OUT} "${text}")
endif()
