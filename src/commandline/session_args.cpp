#include "marionette/commandline/session_args.hpp"

#include <cmath>

#include "marionette/commandline/cli_values.hpp"
#include "marionette/formats/model_file.hpp"
#include "marionette/formats/text.hpp"

namespace marionette::cli {
namespace {

// The bundled list, or an empty one whose note says why it could not be read.
ModelList bundled_list() {
  Result<ModelList> list = load_model_list(bundled_models_dir() / "bundled.list");
  if (list) return std::move(list).value();
  ModelList empty;
  empty.notes.push_back(list.error());
  return empty;
}

Result<Model> initial_model(const ParsedArgs& args, const ModelList& list) {
  if (const auto m = args.get("model")) return load_model_arg(*m, load_options_from(args));
  if (list.entries.empty())
    return make_error("no --model given and no bundled character in " +
                      (bundled_models_dir() / "bundled.list").string());
  return load_model(list.entries.front().path);
}

Result<void> apply_camera(std::string_view text, OrbitCamera& camera) {
  const std::string shown(text);
  std::vector<std::string> parts;
  for (std::size_t pos = 0;;) {
    const std::size_t comma = text.find(',', pos);
    parts.emplace_back(text.substr(pos, comma == std::string_view::npos ? comma : comma - pos));
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  const auto bad = [&] {
    return make_error(
        "--camera: expected yaw,pitch,distance or yaw,pitch,distance,tx,ty,tz "
        "(angles in radians or with 'deg', distance > 0), got " +
        marionette::quoted(shown));
  };
  if (parts.size() != 3 && parts.size() != 6) return bad();
  const auto yaw = parse_angle(parts[0]), pitch = parse_angle(parts[1]);
  const auto distance = parse_number(parts[2]);
  if (!yaw || !pitch || !distance || !(*distance > 0.0)) return bad();
  // every number within the cap (text.hpp), as in files
  for (const std::string& part : parts)
    if (Result<double> v = parse_number_arg(part, "--camera", "a number", true); !v)
      return make_error(v.error());
  if (std::abs(*pitch) > OrbitCamera::kMaxPitch)
    return make_error("--camera: pitch must be within +-89deg, got " +
                      marionette::quoted(parts[1]));
  camera.yaw = *yaw;
  camera.pitch = *pitch;
  camera.distance = *distance;
  if (parts.size() == 6) {
    const auto x = parse_number(parts[3]), y = parse_number(parts[4]), z = parse_number(parts[5]);
    if (!x || !y || !z) return bad();
    camera.target = {*x, *y, *z};
  }
  return {};
}

}  // namespace

std::vector<OptionSpec> session_options(bool model_required) {
  std::vector<OptionSpec> specs = {
      {"model", "FILE",
       model_required ? "model file (.model, .urdf, .bvh, .gltf, .glb, .fbx, .dae, .x), or the "
                        "name of a bundled model (arm2)"
                      : "model file or bundled name (default: the character on key 1)",
       false, model_required},
      {"q", "a,b,...", "joint values in DOF order (default: the animation at --time)"},
      {"time", "SECONDS", "forward-kinematics animation time (default 0)"},
      {"pin", "LINK:lx,ly,lz=wx,wy,wz", "a pin: body point on LINK and its world target", true},
      {"mode", "fk|ik", "forward or inverse kinematics (default: ik with pins, else fk)"},
      {"camera", "yaw,pitch,distance[,tx,ty,tz]",
       "orbit camera: angles in radians or with 'deg' (15deg), metres; target default: framed"},
      {"size", "WxH", "image or window size in pixels (default 800x600)"},
      {"com", "", "show the centre of mass"},
      {"skin", "", "draw and pick the skinned mesh instead of the rigid links (S in the window)"},
      {"links", "", "draw and pick the rigid links, not the model's own mesh (S in the window)"},
  };
  for (OptionSpec& o : model_load_options()) specs.push_back(std::move(o));
  return specs;
}

Result<Viewport> parse_size(std::string_view text) {
  const std::size_t x = text.find('x');
  const auto bad = [&] {
    return make_error("--size: expected WxH with each side " + std::to_string(kMinViewportSide) +
                      ".." + std::to_string(kMaxViewportSide) + ", got " +
                      marionette::quoted(text));
  };
  if (x == std::string_view::npos) return bad();
  const auto w = parse_count(text.substr(0, x)), h = parse_count(text.substr(x + 1));
  if (!w || !h || *w < kMinViewportSide || *h < kMinViewportSide || *w > kMaxViewportSide ||
      *h > kMaxViewportSide)
    return bad();
  return Viewport{*w, *h};
}

Result<PosingSession> session_from_args(const ParsedArgs& args, const Viewport& default_size) {
  Viewport viewport = default_size;
  if (const auto size = args.get("size")) {
    Result<Viewport> v = parse_size(*size);
    if (!v) return make_error(v.error());
    viewport = *v;
  }
  ModelList list = bundled_list();
  Result<Model> model = initial_model(args, list);
  if (!model) return make_error(model.error());
  PosingSession session(std::move(model).value(), viewport);
  session.set_model_list(std::move(list));
  const Skeleton& s = session.skeleton();

  PoseMode mode = args.has("pin") ? PoseMode::kInverse : PoseMode::kForward;
  if (const auto m = args.get("mode")) {
    if (!parse_pose_mode(*m, mode))
      return make_error("--mode: expected 'fk' or 'ik', got " + marionette::quoted(*m));
  }
  if (const auto t = args.get("time")) {
    Result<double> seconds = parse_number_arg(*t, "--time", "a number of seconds");
    if (!seconds) return make_error(seconds.error());
    session.set_animation_time(*seconds);
  }
  session.set_mode(mode);
  if (const auto q = args.get("q")) {
    Result<std::vector<double>> values = parse_exact_list(
        *q, static_cast<std::size_t>(s.dof_count()), "--q", "the model's DOF count");
    if (!values) return make_error(values.error());
    Result<void> set = session.set_q(std::move(values).value());
    if (!set) return make_error("--q: " + set.error());
  }
  // a pose or pins given: exactly those pins (not the feet a standing character plants on entering
  // inverse mode)
  if (args.has("pin") || args.has("q")) session.start_without_pins();
  for (const std::string& text : args.all("pin")) {
    Result<Pin> pin = parse_pin(text, session.model());
    if (!pin) return make_error(pin.error());
    session.add_pin(*pin);
  }
  if (const auto c = args.get("camera")) {
    Result<void> applied = apply_camera(*c, session.camera());
    if (!applied) return make_error(applied.error());
  }
  session.set_show_com(args.has("com"));
  if (args.has("skin") && args.has("links")) return make_error("--skin and --links: choose one");
  if (args.has("skin")) {
    Result<void> skin = session.set_skin_visible(true);
    if (!skin) return make_error("--skin: " + skin.error());
  }
  if (args.has("links")) (void)session.set_skin_visible(false);
  return session;
}

}  // namespace marionette::cli
