// marionette fk: forward kinematics of a model at a given q, as JSON or a table.
#include <cstdio>
#include <ostream>

#include "marionette/commandline/cli_values.hpp"
#include "marionette/commandline/command.hpp"
#include "marionette/formats/json_writer.hpp"
#include "marionette/formats/link_frames.hpp"
#include "marionette/formats/text.hpp"
#include "marionette/kinematics/pose.hpp"

namespace marionette::cli {
namespace {

// The JSON document, or the writer's error (a non-finite number: a bug, see json_writer.hpp).
Result<std::string> fk_json(const Model& model, const Pose& pose) {
  const Skeleton& s = model.skeleton;
  JsonWriter j;
  j.begin_object().key("dof").value(s.dof_count()).key("joints").begin_array();
  for (int i = 0; i < s.joint_count(); ++i) {
    j.begin_object().key("name").value(s.joint_name(i)).key("parent");
    if (s.parent(i) < 0)
      j.null();
    else
      j.value(s.joint_name(s.parent(i)));
    j.key("type").value(joint_type_name(s.joint_type(i)));
    j.key("link").value(s.link(i).name).key("dof").value(s.dof_offset(i));
    // one world axis for 1-DOF joints; multi-DOF and fixed joints have none
    j.key("axis");
    if (s.dof_count(i) == 1) {
      const Vec3& a = pose.dof_axis_world[s.dof_offset(i)];
      const double axis[3] = {a.x, a.y, a.z};
      j.numbers(axis);
    } else {
      j.null();
    }
    // the link's own frame (a URDF link frame: Pinocchio's oMf), link_frames.hpp
    const auto world = world_from_frame(model, pose, i).column_major();
    j.key("world").numbers(world).end_object();
  }
  j.end_array().key("links").begin_array();
  for (int i = 0; i < s.link_count(); ++i) {
    const Vec3 c = link_com_world(s, pose, i);
    const double com[3] = {c.x, c.y, c.z};
    j.begin_object().key("name").value(s.link(i).name).key("com").numbers(com).end_object();
  }
  const Vec3 c = center_of_mass(s, pose);
  const double com[3] = {c.x, c.y, c.z};
  j.end_array().key("com").numbers(com).end_object();
  return j.text();
}

void write_table(const Skeleton& s, const Pose& pose, std::ostream& out) {
  char line[256];
  out << s.name() << ": " << s.joint_count() << " joints, " << s.dof_count() << " DOF\n";
  std::snprintf(line, sizeof line, "%-16s %-10s %-16s %10s %10s %10s\n", "joint", "type", "parent",
                "x", "y", "z");
  out << line;
  for (int i = 0; i < s.joint_count(); ++i) {
    const Vec3& p = pose.world_from_body[i].translation;
    std::snprintf(line, sizeof line, "%-16s %-10s %-16s %10.4f %10.4f %10.4f\n",
                  s.joint_name(i).c_str(), joint_type_name(s.joint_type(i)),
                  s.parent(i) < 0 ? "-" : s.joint_name(s.parent(i)).c_str(), p.x, p.y, p.z);
    out << line;
  }
  const Vec3 c = center_of_mass(s, pose);
  std::snprintf(line, sizeof line, "centre of mass %.4f %.4f %.4f (total %.3f kg)\n", c.x, c.y, c.z,
                s.total_mass());
  out << line;
}

int run(const ParsedArgs& args, std::ostream& out, std::ostream& err) {
  Result<Model> model = load_model_arg(*args.get("model"), load_options_from(args));
  if (!model) {
    err << "marionette fk: " << model.error() << '\n';
    return kExitBadInput;
  }
  print_notes(*model, err, "fk");
  const Skeleton& s = model->skeleton;
  Pose pose(s);
  if (const auto q = args.get("q")) {
    auto values = parse_exact_list(*q, static_cast<std::size_t>(s.dof_count()), "--q",
                                   "the model's DOF count");
    if (!values) {
      err << "marionette fk: " << values.error() << '\n';
      return kExitBadInput;
    }
    pose.q = std::move(values).value();
    forward_kinematics(s, pose);
  }
  if (args.has("json")) {
    Result<std::string> text = fk_json(*model, pose);
    if (!text) {
      err << "marionette fk: " << text.error() << '\n';
      return kExitFailure;
    }
    out << *text << '\n';
  } else {
    write_table(s, pose, out);
  }
  return kExitOk;
}

}  // namespace

Command fk_command() {
  return {"fk",
          "forward kinematics: world transforms, axes and centres of mass at a pose",
          "marionette fk --model FILE [--q a,b,...] [--json]",
          "Evaluates forward kinematics at q (radians for angles, metres for slides; default: the\n"
          "rest pose) and prints each joint's world-from-link transform (a URDF robot's link\n"
          "frame, as Pinocchio's oMf) and world axis, each\n"
          "link's centre of mass and the whole body's. Joints are listed parents first.",
          with_model_load_options(
              {{"model", "FILE",
                "model file (.model, .urdf, .bvh, .gltf, ...), or a bundled model's name (arm2)",
                false, true},
               {"q", "a,b,...", "joint values in DOF order, one per DOF"},
               {"json", "", "print JSON instead of a table"}}),
          run};
}

}  // namespace marionette::cli
