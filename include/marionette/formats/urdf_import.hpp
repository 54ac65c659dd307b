// URDF import: a robot description (ROS's Unified Robot Description Format) as a Model.
//
// Supported: <link> with <visual> (<origin xyz rpy>, <geometry> box / cylinder / sphere / mesh,
// <material> by name or with <color rgba>) and <inertial> (<origin xyz>, <mass value>); <joint>
// of type revolute, continuous, prismatic and fixed with <parent link>, <child link>, <origin xyz
// rpy>, <axis xyz> and <limit lower upper>; top-level <material> definitions. Everything else
// (<collision>, <dynamics>, <transmission>, <gazebo>, ...) is ignored, as other URDF readers do.
//
// Frames: a URDF link frame is rotated; Marionette's rest body frames are world-aligned at each
// joint centre (skeleton.hpp). So each link's rest world transform T_link is computed root to tip
// (T_child = T_parent * origin_joint), joint centres and axes are put in world coordinates, and
// the rotation of T_link is baked into the link's shapes and centre of mass. At q = 0 the two
// agree point for point; a revolute joint turns by q about its axis, a prismatic one slides by q
// along it, as in URDF.
//
// The URDF link frames are kept as Model::body_from_frame (link_frames.hpp), so what the user
// sees and gives (fk's world transforms, --pin body points, --orient) is in the link frames.
//
// The root link (the one that is no joint's child) becomes a fixed root joint named after it.
// <mesh filename scale> visuals are loaded (mesh_import.hpp; file names resolved as
// mesh_paths.hpp says) into Model::mesh, each vertex riding on its link, in the mesh's colours
// (else the visual's material, else grey). A link drawn only with meshes also gets capsules
// between its joint and its children's (bone_geometry.hpp): they give it mass when it has no
// <inertial>, are the rigid view of the window's S key, and are drawn instead of a mesh that
// cannot be read (one note per such file in Model::notes). <collision> is never drawn. <mimic> is
// ignored (the joint moves on its own), also noted.
//
// Marionette extension, ignored by other URDF readers: a top-level element
//   <marionette damping="0.001">
//     <animate joint="NAME" amplitude="A" period="P" phase="PH" offset="O"/>   (radians, metres)
//   </marionette>
// gives the recommended IK damping and the forward-kinematics animation (model.hpp's SineTerm).
// Without a damping attribute the recommendation is 0.01 L^2, L the skeleton's characteristic
// length (delta has units of length^2).
//
// Errors are one line "FILE:LINE: what was expected", LINE being the XML element's line: malformed
// XML, a missing <robot>, unknown joint types, missing or unknown parent and child links, a link
// with two parents, cycles, more than one root, bad or non-finite numbers.
#pragma once

#include <filesystem>
#include <string_view>

#include "marionette/formats/load_options.hpp"
#include "marionette/formats/model.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette {

// Parses URDF text; `file_name` is used in error messages, notes and Model::source, and its
// folder is where relative mesh file names start.
Result<Model> parse_urdf(std::string_view text, std::string_view file_name,
                         const LoadOptions& options = {});

// Reads a .urdf file.
Result<Model> load_urdf_file(const std::filesystem::path& path, const LoadOptions& options = {});

}  // namespace marionette
