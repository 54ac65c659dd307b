#include "test_models.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "marionette/formats/model_file.hpp"
#include "marionette/formats/model_list.hpp"
#include "run_command.hpp"

namespace marionette::test {

std::vector<std::string> bundled_model_paths() {
  std::vector<std::string> paths;
  for (const auto& e : std::filesystem::directory_iterator(models_dir()))
    if (e.path().extension() == ".model" || e.path().extension() == ".urdf")
      paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  return paths;
}

Model load_bundled(const std::string& file_name) {
  Result<Model> m = load_model(models_dir() + "/" + file_name);
  if (!m) {
    std::fprintf(stderr, "cannot load bundled model: %s\n", m.error().c_str());
    std::abort();
  }
  return std::move(m).value();
}

std::vector<std::string> bundled_list_files() {
  std::vector<std::string> files;
  const Result<ModelList> list = load_model_list(models_dir() + "/bundled.list");
  if (list)
    for (const ModelListEntry& e : list->entries) files.push_back(e.file);
  return files;
}

std::vector<double> animated_q(const Model& model, double seconds) {
  std::vector<double> q;
  sample_model_motion(model, seconds, q);
  return q;
}

namespace {

Shape capsule_along(const Vec3& to, double radius) {
  Shape s;
  s.type = ShapeType::kCapsule;
  s.from = Vec3(0.0);
  s.to = to;
  s.size = Vec3(radius);
  return s;
}

}  // namespace

Skeleton make_chain(JointType type, int links) {
  std::vector<JointDesc> joints;
  const Vec3 step(0.05, 0.1, 0.25);
  for (int i = 0; i < links; ++i) {
    JointDesc d;
    d.name = "j" + std::to_string(i);
    d.type = type;
    d.parent = i - 1;
    d.center = step * static_cast<double>(i);
    const Vec3 axes[] = {{1, 0, 0.3}, {0, 1, 0}, {0.2, -0.4, 1}};
    d.axis = axes[i % 3];
    d.link.shapes.push_back(capsule_along(step, 0.03));
    joints.push_back(d);
  }
  return std::move(Skeleton::create("chain", joints)).value();
}

Skeleton make_mixed_tree() {
  std::vector<JointDesc> j(7);
  j[0] = {"root", JointType::kFree, -1, {0, 0, 1}, {0, 0, 1}, {}, {}, {}, {}, false, false};
  j[1] = {"hip", JointType::kSpherical, 0, {0.2, 0, 0.9}, {0, 0, 1}, {}, {}, {}, {}, false, false};
  j[2] = {"knee", JointType::kRevolute, 1, {0.2, 0.05, 0.5}, {1, 0, 0}, {}, {}, {}, {}, false,
          false};
  j[3] = {"slide", JointType::kPrismatic, 0, {-0.2, 0, 1.1}, {0, 1, 1}, {}, {}, {}, {}, false,
          false};
  j[4] = {"wrist", JointType::kSpherical, 3, {-0.5, 0.1, 1.2}, {0, 0, 1}, {}, {}, {}, {}, false,
          false};
  j[5] = {"tool", JointType::kFixed, 4, {-0.7, 0.1, 1.25}, {0, 0, 1}, {}, {}, {}, {}, false, false};
  j[6] = {"finger", JointType::kRevolute, 5, {-0.8, 0.12, 1.3}, {0, 1, 0.5}, {}, {}, {}, {}, false,
          false};
  const Vec3 tips[] = {{0.2, 0, -0.1},  {0, 0.05, -0.4},    {0, 0, -0.4}, {-0.3, 0.1, 0.1},
                       {-0.2, 0, 0.05}, {-0.1, 0.02, 0.05}, {-0.1, 0, 0}};
  for (int i = 0; i < 7; ++i) {
    j[i].link.name = j[i].name + "_link";
    j[i].link.shapes.push_back(capsule_along(tips[i], 0.04));
  }
  return std::move(Skeleton::create("mixed", j)).value();
}

std::vector<double> random_q(const Skeleton& s, std::mt19937& rng, double range, double fraction) {
  std::vector<double> q(static_cast<std::size_t>(s.dof_count()));
  for (int k = 0; k < s.dof_count(); ++k) {
    const double lo = std::isfinite(s.lower(k)) ? s.lower(k) : -range;
    const double hi = std::isfinite(s.upper(k)) ? s.upper(k) : range;
    const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo) * fraction;
    q[k] = std::uniform_real_distribution<double>(mid - half, mid + half)(rng);
  }
  return q;
}

Vec3 random_body_point(const Skeleton& s, int link, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double size = 0.1 * s.characteristic_length();
  Vec3 base(0.0);
  if (!s.link(link).shapes.empty()) base = s.link(link).shapes[0].body_from_shape.translation;
  return base + size * Vec3(u(rng), u(rng), u(rng));
}

}  // namespace marionette::test
