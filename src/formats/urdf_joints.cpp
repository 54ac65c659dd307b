// URDF joints: <joint> of type revolute, continuous, prismatic or fixed, its <parent> and <child>
// links (each link the child of one joint at most), its <origin> (the child's frame in the
// parent's), <axis> (in the joint frame) and <limit>.
#include <string>

#include "urdf_parser.hpp"

namespace marionette::urdf {

bool UrdfParser::link_reference(const XMLElement* joint, const char* which,
                                const std::string& joint_name, int& out) {
  const XMLElement* e = joint->FirstChildElement(which);
  if (!e)
    return fail(joint->GetLineNum(),
                "joint " + in_quotes(joint_name) + " needs a <" + which + " link=\"...\"/>");
  std::string name;
  if (!required_attribute(e, "link", name)) return false;
  const auto it = link_index_.find(name);
  if (it == link_index_.end())
    return fail(e->GetLineNum(), std::string(which) + " link " + in_quotes(name) + " of joint " +
                                     in_quotes(joint_name) + " is not a <link> in this file");
  out = it->second;
  return true;
}

bool UrdfParser::parse_joint(const XMLElement* e) {
  UrdfJoint j;
  j.line = e->GetLineNum();
  if (!required_attribute(e, "name", j.name)) return false;
  if (!is_valid_utf8(j.name)) return fail(j.line, "joint name is not valid UTF-8");
  if (const std::string why = name_problem(j.name, true); !why.empty())
    return fail(j.line, "joint name " + in_quotes(j.name) + " " + why);
  if (joint_index_.count(j.name)) return fail(j.line, "duplicate joint name " + in_quotes(j.name));
  std::string type;
  if (!required_attribute(e, "type", type)) return false;
  const bool continuous = type == "continuous";
  if (type == "revolute" || continuous)
    j.type = JointType::kRevolute;
  else if (type == "prismatic")
    j.type = JointType::kPrismatic;
  else if (type == "fixed")
    j.type = JointType::kFixed;
  else if (type == "floating" || type == "planar")
    return fail(j.line, "joint type " + in_quotes(type) +
                            " is not supported (expected revolute, continuous, prismatic or "
                            "fixed)");
  else
    return fail(j.line, "unknown joint type " + in_quotes(type) +
                            " (expected revolute, continuous, prismatic or fixed)");

  // the tree: parent and child links
  if (!link_reference(e, "parent", j.name, j.parent) ||
      !link_reference(e, "child", j.name, j.child))
    return false;
  if (j.parent == j.child)
    return fail(j.line, "joint " + in_quotes(j.name) + " has link " +
                            in_quotes(links_[j.parent].name) + " as both parent and child");
  UrdfLink& child = links_[j.child];
  if (child.parent_joint >= 0) {
    const UrdfJoint& first = joints_[child.parent_joint];
    return fail(j.line, "link " + in_quotes(child.name) + " has two parents: joint " +
                            in_quotes(first.name) + " (line " + std::to_string(first.line) +
                            ") and joint " + in_quotes(j.name) + " both name it as their child");
  }

  // frame, axis, limits
  if (!origin(e, j.parent_from_joint)) return false;
  if (j.type != JointType::kFixed) {
    if (const XMLElement* axis = e->FirstChildElement("axis")) {
      if (!vec3_attribute(axis, "xyz", j.axis, true)) return false;
      if (norm(j.axis) < kMinAxisLength)
        return fail(axis->GetLineNum(),
                    "<axis xyz> of joint " + in_quotes(j.name) + " has zero length");
    }
    const XMLElement* limit = e->FirstChildElement("limit");
    if (!continuous) {
      if (!limit)
        return fail(j.line, type + " joint " + in_quotes(j.name) +
                                " needs a <limit lower=... upper=...> (use type continuous "
                                "for an unlimited revolute joint)");
      // URDF: both default to 0
      if (!number_attribute(limit, "lower", j.lower, false) ||
          !number_attribute(limit, "upper", j.upper, false))
        return false;
      if (j.lower > j.upper)
        return fail(limit->GetLineNum(),
                    "<limit lower> is above <limit upper> for joint " + in_quotes(j.name));
      j.limited = true;
    }
  }
  j.mimic = e->FirstChildElement("mimic") != nullptr;
  joint_index_[j.name] = static_cast<int>(joints_.size());
  child.parent_joint = static_cast<int>(joints_.size());
  joints_.push_back(std::move(j));
  return true;
}

}  // namespace marionette::urdf
