// Inside the URDF importer (urdf_import.hpp): the parser, and what it reads the file into before
// the skeleton is built. Its member functions are spread over the files named for the elements they
// read:
//   urdf_import.cpp      the document (<robot>, <material>, <marionette>) and the entry points
//   urdf_attributes.cpp  attributes: names, numbers, <origin>, <color>
//   urdf_links.cpp       <link>: <visual> (geometry, material) and <inertial>
//   urdf_joints.cpp      <joint>: type, parent and child, <origin>, <axis>, <limit>
//   urdf_tree.cpp        the links in tree order (one root, no cycles), the Model built from them
//   urdf_frames.cpp      URDF's rotated frames baked into Marionette's world-aligned rest frames
#pragma once

#include <tinyxml2.h>

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "marionette/formats/model.hpp"
#include "marionette/formats/text.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette::urdf {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

inline std::string in_quotes(std::string_view s) {
  return quoted(s);
}

enum class Geometry { kBox, kCylinder, kSphere, kMesh };

struct Visual {
  int line = 0;
  Rigid link_from_visual;
  Geometry geometry = Geometry::kBox;
  Vec3 size{0.0};  // box: full extents
  double radius = 0.0, length = 0.0;
  Vec3 color = kDefaultShapeColor;
  bool has_color = false;  // from a material (else kDefaultShapeColor: URDF readers draw them grey)
};

struct UrdfLink {
  std::string name;
  int line = 0;
  std::vector<Visual> visuals;
  bool has_mass = false, has_com = false;
  double mass = 0.0;
  Vec3 com_link{0.0};
  int parent_joint = -1;
};

struct UrdfJoint {
  std::string name;
  int line = 0;
  JointType type = JointType::kFixed;
  bool limited = false;
  double lower = 0.0, upper = 0.0;
  int parent = -1, child = -1;  // link indices
  Rigid parent_from_joint;
  Vec3 axis{1, 0, 0};
  bool mimic = false;
};

struct Material {
  bool has_color = false;
  Vec3 color = kDefaultShapeColor;
};

// Marionette's joints as the frame baking makes them from the links in tree order, with what the
// robot's assembly needs to know about them.
struct BakedJoints {
  std::vector<JointDesc> descs;  // Marionette joints, parents first
  std::vector<int> index_of;     // URDF link -> Marionette joint index
  std::vector<int> lines;    // Marionette joint -> the line of its URDF <joint> (or root <link>)
  int mesh_count = 0;        // mesh visuals, not loaded
  std::string mesh_links;    // the links drawn only with meshes, quoted, comma-separated
  std::string mimic_joints;  // the joints with a <mimic>, quoted, comma-separated
};

class UrdfParser {
 public:
  UrdfParser(std::string_view text, std::string_view file) : text_(text), file_(file) {}

  // The whole import: the file parsed, the tree ordered, the frames baked, the skeleton built.
  Result<Model> run();

 private:
  struct PendingAnimation {
    std::string joint;
    int line = 0;
    SineTerm term;
  };

  // Sets the error "FILE:LINE: what" and returns false.
  bool fail(int line, const std::string& what);

  // --- attributes (urdf_attributes.cpp) ---------------------------------------------------------
  bool required_attribute(const XMLElement* e, const char* name, std::string& out);
  bool numbers_attribute(const XMLElement* e, const char* name, double* out, std::size_t count,
                         bool required);
  bool vec3_attribute(const XMLElement* e, const char* name, Vec3& out, bool required);
  bool number_attribute(const XMLElement* e, const char* name, double& out, bool required);
  bool positive_attribute(const XMLElement* e, const char* name, double& out);
  bool origin(const XMLElement* parent, Rigid& out);
  bool color(const XMLElement* material, Material& out);

  // --- document (urdf_import.cpp) ---------------------------------------------------------------
  bool parse_document(const XMLDocument& doc);
  bool define_material(const XMLElement* m, bool top_level);
  bool parse_extension(const XMLElement* ext);

  // --- links (urdf_links.cpp) -------------------------------------------------------------------
  bool parse_link(const XMLElement* e);
  bool parse_visual(const XMLElement* v, Visual& out);

  // --- joints (urdf_joints.cpp) -----------------------------------------------------------------
  bool link_reference(const XMLElement* joint, const char* which, const std::string& joint_name,
                      int& out);
  bool parse_joint(const XMLElement* e);

  // --- the skeleton (urdf_tree.cpp, urdf_frames.cpp) --------------------------------------------
  bool order_links(std::vector<int>& order);
  BakedJoints bake_frames(const std::vector<int>& order) const;
  Result<Model> build();

  std::string_view text_;
  std::string_view file_;
  std::string error_;
  std::string name_;
  double damping_ = Model::kDefaultDamping;
  bool damping_given_ = false;  // <marionette damping>; else scaled to the robot's size
  std::map<std::string, Material, std::less<>> materials_;
  std::vector<UrdfLink> links_;
  std::vector<UrdfJoint> joints_;
  std::map<std::string, int, std::less<>> link_index_, joint_index_;
  std::vector<PendingAnimation> animation_;
};

// Why a URDF name cannot become a name in a .model file, or "" if it can (urdf_attributes.cpp).
std::string name_problem(const std::string& name, bool one_word);

}  // namespace marionette::urdf
