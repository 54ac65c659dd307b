// marionette_frame_bench: the whole frame of the posing window, headless: the IK steps the window
// takes for its pins (PosingSession::update) plus the draw at 800x600 (the renderer and the panel,
// on OSMesa's llvmpipe, as `marionette render --ui` draws it), for every bundled character with
// 10 pins whose targets are being dragged along small circles, and for the skinned hand and
// humanoid (the window's S: the skin drawn by linear blend skinning, its rigid pieces as shapes),
// whose cursor also hovers the skin every frame, as a mouse moving over the window makes it pick.
//
// One benchmark per character, wall time per frame (llvmpipe draws on its own threads, so the
// CPU time of this thread would miss most of the drawing). Counters split the frame: ik_ms (the
// solver steps), pick_ms (the hover's picking, skinned frames only) and draw_ms (draw, finish
// and read back the pixels, which the window does not do: the window's frame is a little cheaper
// than this), and cpu_ms, the process's CPU time per frame over all its threads (llvmpipe's
// included): the work a frame takes, which other programs loading the machine change less than
// the wall time. Besides the bundled characters (the hand and the humanoid also skinned): a
// 114k-triangle meshed robot (scripts/make_meshed_arm.py --segments 92, written into the build
// folder), and loading it and a 54-joint skinned character (assimp-testmodels' X/BCN_Epileptic.X)
// from their files (load/..., wall time per load).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "marionette/formats/model_file.hpp"
#include "marionette/formats/model_list.hpp"
#include "marionette/headless/offscreen.hpp"
#include "marionette/kinematics/pose.hpp"
#include "marionette/session/posing_session.hpp"

namespace marionette {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kPins = 10;
constexpr double kFrameSeconds = 1.0 / 60.0;
constexpr double kDragRadiusFraction = 0.05;  // of the character's size
constexpr double kDragTurnsPerSecond = 0.5;
const long kRefreshFrames = std::lround(render::PanelStats::kRefreshSeconds / kFrameSeconds);

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The CPU time this process has used, over all its threads, milliseconds.
double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// Pins on the links that move, spread over them, at the links' centres of mass; targets start
// where the points are.
void add_pins(PosingSession& session) {
  const Skeleton& s = session.skeleton();
  std::vector<int> movable;
  for (int i = 1; i < s.link_count(); ++i) movable.push_back(i);
  if (movable.empty()) movable.push_back(0);
  for (int p = 0; p < kPins; ++p) {
    const int pick =
        static_cast<int>(movable.size()) - 1 - (p * static_cast<int>(movable.size()) / kPins);
    Pin pin;
    pin.link = movable[static_cast<std::size_t>(pick)];
    // two pins on one link (a short chain) sit at different points
    pin.p_body = s.link(pin.link).com_body + Vec3(0.0, 0.01 * (p % 3), 0.0);
    pin.target = session.pose().world_from_body[pin.link].apply(pin.p_body);
    session.add_pin(pin);
  }
}

void frame(benchmark::State& state, const std::filesystem::path& model_path, bool skinned) {
  Result<Model> model = load_model(model_path);
  if (!model) {
    state.SkipWithError(model.error().c_str());
    return;
  }
  const Viewport viewport{800, 600};
  PosingSession session(std::move(*model), viewport);
  session.set_mode(PoseMode::kInverse);
  if (skinned) {
    Result<void> shown = session.set_skin_visible(true);
    if (!shown) {
      state.SkipWithError(shown.error().c_str());
      return;
    }
  }
  add_pins(session);
  std::vector<Vec3> start;
  for (const Pin& p : session.pins()) start.push_back(p.target);
  const double radius = kDragRadiusFraction * session.skeleton().characteristic_length();

  Result<std::unique_ptr<headless::OffscreenRenderer>> renderer =
      headless::OffscreenRenderer::create(viewport);
  if (!renderer) {
    state.SkipWithError(renderer.error().c_str());
    return;
  }
  render::PanelStats stats;
  // one frame untimed: the first one compiles the shaders and uploads the meshes (the skin's
  // levels of detail among them), which a window pays once at its start, not per frame
  if (Result<media::Image> first = (*renderer)->render(session, /*ui=*/true, stats); !first) {
    state.SkipWithError(first.error().c_str());
    return;
  }
  double ik_ms = 0.0, pick_ms = 0.0, draw_ms = 0.0, t = 0.0;
  long frames = 0;
  const double cpu0 = process_cpu_ms();
  for (auto _ : state) {
    const Clock::time_point t0 = Clock::now();
    t += kFrameSeconds;
    for (int p = 0; p < static_cast<int>(start.size()); ++p) {
      const double a = 2.0 * M_PI * kDragTurnsPerSecond * t + p;
      session.set_pin_target(
          p, start[static_cast<std::size_t>(p)] + radius * Vec3(std::cos(a), 0.0, std::sin(a)));
    }
    session.update(kFrameSeconds);
    const double ik = ms_since(t0);
    // the skinned frames: the cursor moves over the character, which hovers (picks) the skin
    const Clock::time_point tp = Clock::now();
    if (skinned) {
      const double a = 2.0 * M_PI * kDragTurnsPerSecond * t;
      session.mouse_move({500.0 + 80.0 * std::cos(a), 300.0 + 80.0 * std::sin(a)});
    }
    const double pick = ms_since(tp);
    const Clock::time_point t1 = Clock::now();
    Result<media::Image> image = (*renderer)->render(session, /*ui=*/true, stats);
    const double draw = ms_since(t1);
    if (!image) {
      state.SkipWithError(image.error().c_str());
      return;
    }
    benchmark::DoNotOptimize(image->rgb.data());
    ik_ms += ik;
    pick_ms += pick;
    draw_ms += draw;
    // the panel's figures, refreshed as the window refreshes them (the panel is redrawn then)
    if (++frames % kRefreshFrames == 0) {
      const double n = static_cast<double>(frames);
      const double work = ik_ms + pick_ms + draw_ms;
      stats = {true, work / n, ik_ms / n, draw_ms / n, 1000.0 * n / work};
    }
    state.SetIterationTime((ik + pick + draw) / 1000.0);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["cpu_ms"] = (process_cpu_ms() - cpu0) / n;
  state.counters["ik_ms"] = ik_ms / n;
  state.counters["pick_ms"] = pick_ms / n;
  state.counters["draw_ms"] = draw_ms / n;
  state.counters["residual_mm"] = 1000.0 * session.residual();
}

// Loading a character file, the whole of load_model (reading, meshes, skin, clips).
void load(benchmark::State& state, const std::filesystem::path& model_path) {
  std::size_t triangles = 0;
  for (auto _ : state) {
    const Clock::time_point t0 = Clock::now();
    Result<Model> model = load_model(model_path);
    if (!model) {
      state.SkipWithError(model.error().c_str());
      return;
    }
    triangles = model->mesh ? model->mesh->triangle_count() : 0;
    state.SetIterationTime(ms_since(t0) / 1000.0);
    state.counters["joints"] = model->skeleton.joint_count();
  }
  state.counters["triangles"] = static_cast<double>(triangles);
}

}  // namespace
}  // namespace marionette

int main(int argc, char** argv) {
  using namespace marionette;
  Result<ModelList> list =
      load_model_list(std::filesystem::path(MARIONETTE_MODELS_DIR) / "bundled.list");
  if (!list) {
    std::fprintf(stderr, "marionette_frame_bench: %s\n", list.error().c_str());
    return 1;
  }
  std::vector<std::filesystem::path> characters;
  for (const ModelListEntry& e : list->entries) characters.push_back(e.path);
  // the big meshed robot, when the build wrote it
  const std::filesystem::path big =
      std::filesystem::path(MARIONETTE_BENCH_MODELS_DIR) / "meshed_arm_100k.urdf";
  if (std::filesystem::exists(big)) characters.push_back(big);
  for (const std::filesystem::path& path : characters) {
    const std::string stem = path.stem().string();
    for (const bool skinned : {false, true}) {
      if (skinned && stem != "hand" && stem != "humanoid") continue;
      const std::string name = "frame/" + stem + (skinned ? "_skin" : "");
      benchmark::RegisterBenchmark(name.c_str(), frame, path, skinned)
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond)
          ->MinTime(1.0);
    }
  }
  const std::filesystem::path skinned = "/usr/share/assimp/models/X/BCN_Epileptic.X";
  for (const std::filesystem::path& path : {big, skinned})
    if (std::filesystem::exists(path))
      benchmark::RegisterBenchmark(("load/" + path.stem().string()).c_str(), load, path)
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond)
          ->MinTime(1.0);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
