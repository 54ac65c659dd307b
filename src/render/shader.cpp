#include "shader.hpp"

#include <cstdio>
#include <vector>

#include "shader_sources.hpp"

namespace marionette::render {
namespace {

std::string info_log(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program)
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> text(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
  if (is_program)
    glGetProgramInfoLog(object, length, nullptr, text.data());
  else
    glGetShaderInfoLog(object, length, nullptr, text.data());
  return text.data();
}

Result<GLuint> compile(const std::string& name, GLenum stage) {
  const ShaderSource* source = find_shader_source(name);
  if (!source) return make_error("shaders/" + name + ": no such shader was embedded");
  const GLuint shader = glCreateShader(stage);
  GL_CHECK(glShaderSource(shader, 1, &source->text, nullptr));
  GL_CHECK(glCompileShader(shader));
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string message = shader_log_error(name, info_log(shader, false));
    glDeleteShader(shader);
    return make_error(message);
  }
  return shader;
}

}  // namespace

std::string shader_log_error(const std::string& name, const std::string& log) {
  const std::string line = log.substr(0, log.find('\n'));
  int source = 0, row = 0, column = 0, used = 0;
  if (std::sscanf(line.c_str(), "%d:%d(%d): %n", &source, &row, &column, &used) == 3 && used > 0)
    return "shaders/" + name + ":" + std::to_string(row) + ": " + line.substr(used);
  return "shaders/" + name + ": " + line;
}

Result<Program> Program::build(const std::string& vertex_name, const std::string& fragment_name,
                               std::span<const char* const> feedback_varyings) {
  Result<GLuint> vs = compile(vertex_name, GL_VERTEX_SHADER);
  if (!vs) return make_error(vs.error());
  Result<GLuint> fs = compile(fragment_name, GL_FRAGMENT_SHADER);
  if (!fs) {
    glDeleteShader(*vs);
    return make_error(fs.error());
  }
  const GLuint program = glCreateProgram();
  GL_CHECK(glAttachShader(program, *vs));
  GL_CHECK(glAttachShader(program, *fs));
  if (!feedback_varyings.empty())
    GL_CHECK(glTransformFeedbackVaryings(program, static_cast<GLsizei>(feedback_varyings.size()),
                                         feedback_varyings.data(), GL_INTERLEAVED_ATTRIBS));
  GL_CHECK(glLinkProgram(program));
  glDeleteShader(*vs);
  glDeleteShader(*fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    const std::string log = info_log(program, true);
    glDeleteProgram(program);
    return make_error("shaders/" + vertex_name + " + " + fragment_name +
                      ": link failed: " + log.substr(0, log.find('\n')));
  }
  return Program(program);
}

Program& Program::operator=(Program&& other) noexcept {
  if (this != &other) {
    if (id_) glDeleteProgram(id_);
    id_ = other.id_;
    other.id_ = 0;
  }
  return *this;
}

Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

}  // namespace marionette::render
