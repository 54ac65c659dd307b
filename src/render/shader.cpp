#include "shader.hpp"

#include <algorithm>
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

// A shader's text with each `#include "FILE"` line replaced by that embedded file, between
// #line directives that keep the compiler's line numbers those of the files (source 0 the shader,
// k the k-th included file, whose name is included[k - 1]). Included files include nothing.
Result<std::string> expand_includes(const std::string& name, const std::string& text,
                                    std::vector<std::string>& included) {
  const std::string directive = "#include \"";
  std::string out;
  std::size_t from = 0;
  int line = 1;  // of `from` in the shader
  for (;;) {
    // the newline before the directive (the previous include's own, if it ended there)
    const std::size_t at = text.find("\n" + directive, from == 0 ? 0 : from - 1);
    if (at == std::string::npos) break;
    const std::size_t start = at + 1 + directive.size();
    const std::size_t quote = text.find('"', start);
    const std::size_t end = text.find('\n', start);
    line += static_cast<int>(std::count(text.begin() + from, text.begin() + at + 1, '\n'));
    if (quote == std::string::npos || quote > end)
      return make_error("shaders/" + name + ":" + std::to_string(line) +
                        ": expected #include \"FILE\"");
    const std::string file = text.substr(start, quote - start);
    const ShaderSource* library = find_shader_source(file);
    if (!library)
      return make_error("shaders/" + name + ":" + std::to_string(line) + ": #include \"" + file +
                        "\": no such file");
    included.push_back(file);
    out += text.substr(from, at + 1 - from) + "#line 1 " + std::to_string(included.size()) + "\n" +
           library->text + "\n#line " + std::to_string(line + 1) + " 0\n";
    if (end == std::string::npos) return out;
    from = end + 1;
    ++line;
  }
  return out + text.substr(from);
}

Result<GLuint> compile(const std::string& name, GLenum stage) {
  const ShaderSource* source = find_shader_source(name);
  if (!source) return make_error("shaders/" + name + ": no such shader was embedded");
  std::vector<std::string> included;
  Result<std::string> text = expand_includes(name, source->text, included);
  if (!text) return make_error(text.error());
  const GLuint shader = glCreateShader(stage);
  const char* pointer = text->c_str();
  GL_CHECK(glShaderSource(shader, 1, &pointer, nullptr));
  GL_CHECK(glCompileShader(shader));
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string message = shader_log_error(name, info_log(shader, false), included);
    glDeleteShader(shader);
    return make_error(message);
  }
  return shader;
}

}  // namespace

std::string shader_log_error(const std::string& name, const std::string& log,
                             const std::vector<std::string>& included) {
  const std::string line = log.substr(0, log.find('\n'));
  int source = 0, row = 0, column = 0, used = 0;
  if (std::sscanf(line.c_str(), "%d:%d(%d): %n", &source, &row, &column, &used) == 3 && used > 0) {
    const bool library = source >= 1 && source <= static_cast<int>(included.size());
    return "shaders/" + (library ? included[static_cast<std::size_t>(source - 1)] : name) + ":" +
           std::to_string(row) + ": " + line.substr(used);
  }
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
