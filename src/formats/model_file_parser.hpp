// Inside the .model loader (model_file.hpp; the format is documented in models/README.md): the
// line parser and the joints it reads before the skeleton is built. Its member functions are
// spread over the files named for the lines they read:
//   model_file_lines.cpp      the line loop, the tokens and their numbers, the top-level keywords
//   model_file_joints.cpp     a joint block: 'joint NAME TYPE' and its parent, center, axis,
//                             limit, weight, link, color, mass and com lines
//   model_file_shapes.cpp     a link's shape lines (box, sphere, ellipsoid, cylinder, capsule)
//   model_file_animation.cpp  'animate' lines
//   model_file.cpp            the skeleton and Model built from the joints read, and the entry
//                             points; model_file_writer.cpp writes the format back (format_model)
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "marionette/formats/model.hpp"
#include "marionette/formats/text.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette::model_format {

// The only format version so far.
constexpr int kFormatVersion = 1;

inline std::string in_quotes(std::string_view s) {
  return quoted(s);
}

// A joint being read, with the line numbers needed for later errors.
struct PendingJoint {
  JointDesc desc;
  int line = 0;
  bool center_given = false;
  bool axis_given = false;
  bool limit_given = false;
  bool weight_given = false;
  bool link_given = false;
  Vec3 color = kDefaultShapeColor;
};

class Parser {
 public:
  Parser(std::string_view text, std::string_view file)
      : text_(skip_byte_order_mark(text)), file_(file) {}

  // The whole load: every line parsed, then the skeleton built (finish).
  Result<Model> run();

 private:
  struct PendingAnimation {
    int joint;
    int line;
    SineTerm term;
  };

  // --- lines and tokens (model_file_lines.cpp) --------------------------------------------------
  // Set the error "FILE:LINE: what" (this line, or `line`) and return false.
  bool fail(const std::string& what);
  bool fail_at(int line, const std::string& what);
  bool want_values(std::string_view key, std::size_t n, const char* what);
  bool number_at(std::size_t i, double& out, bool angle, const char* what);
  bool vec3_at(std::size_t i, Vec3& out, bool angle, const char* what);
  bool name_at(std::size_t i, std::string& out, const char* what);
  bool parse_line(std::string_view line);

  // --- joint blocks (model_file_joints.cpp) -----------------------------------------------------
  bool parse_joint_header();
  // Whether DOF k of a joint like `d` is an angle (else a length).
  bool rotational_dof(const JointDesc& d, int k) const;
  bool parse_joint_line(PendingJoint& j);
  bool check_color(const Vec3& c);

  // --- shapes (model_file_shapes.cpp) and animation (model_file_animation.cpp) ------------------
  bool parse_shape(PendingJoint& j, ShapeType type);
  bool parse_animate();

  // --- the model (model_file.cpp) ---------------------------------------------------------------
  Result<Model> finish();

  std::string_view text_;
  std::string_view file_;
  int line_ = 0;
  std::vector<std::string_view> tok_;
  std::string error_;
  std::string name_;
  double density_ = Skeleton::kDefaultDensity;
  double damping_ = Model::kDefaultDamping;
  std::vector<PendingJoint> joints_;
  std::map<std::string, int, std::less<>> index_;
  // DOF name -> the joint it belongs to (no two DOF may share a name: clips name them)
  std::map<std::string, int, std::less<>> dof_owner_;
  std::map<std::string, int, std::less<>> header_lines_;  // name, density, damping -> line
  std::vector<PendingAnimation> animation_;
};

// Whether `text` names a shape type (box, sphere, ...), and which (model_file_shapes.cpp).
bool parse_shape_type(std::string_view text, ShapeType& out);

}  // namespace marionette::model_format
