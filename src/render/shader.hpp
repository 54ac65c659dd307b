// A linked GLSL program built from two embedded shaders (shaders/NAME.vert, shaders/NAME.frag).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "gl.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette::render {

// The first line of a driver's info log as an error naming the shader file and line: Mesa's
// "0:12(5): error: ..." becomes "shaders/NAME:12: error: ...", and "2:7(2): ..." names the
// second file the shader included (`included`), line 7.
std::string shader_log_error(const std::string& name, const std::string& log,
                             const std::vector<std::string>& included = {});

class Program {
 public:
  // Compiles and links; a failure is one line naming the shader file and line, as the driver
  // reported it: "shaders/mesh.frag:12: error: 'foo' undeclared". Vertex outputs named in
  // feedback_varyings are captured by transform feedback, interleaved, in that order.
  static Result<Program> build(const std::string& vertex_name, const std::string& fragment_name,
                               std::span<const char* const> feedback_varyings = {});

  Program() = default;
  Program(Program&& other) noexcept : id_(other.id_) { other.id_ = 0; }
  Program& operator=(Program&& other) noexcept;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  ~Program();

  GLuint id() const { return id_; }
  // The location of a uniform (-1 if the program has none of that name, which GL ignores).
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  explicit Program(GLuint id) : id_(id) {}
  GLuint id_ = 0;
};

}  // namespace marionette::render
