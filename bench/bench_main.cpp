// Marionette's benchmarks: FK, the tip Jacobian, one DLS step and a full solve, on identical
// chains in Marionette, Orocos KDL and (when built with it) Pinocchio, timed in one process; and
// Marionette alone on the bundled hand and humanoid with 5 pins.
//
//   marionette_bench [google benchmark flags]   cross-checks every peer, then times
//   marionette_bench --check                    cross-checks only (the CI smoke run uses this)
//   marionette_bench --count OP CHAIN LIB N     runs one operation N times with callgrind's
//                                               instrumentation on only around it (use under
//                                               valgrind --tool=callgrind --collect-atstart=no)
#include <benchmark/benchmark.h>
#include <valgrind/callgrind.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>

#include "marionette/formats/model_file.hpp"
#include "marionette/kinematics/dls.hpp"
#include "peer.hpp"

#ifndef MARIONETTE_MODELS_DIR
#define MARIONETTE_MODELS_DIR "models"
#endif

namespace marionette::bench {
namespace {

// Peers must agree with us to this, metres or metres per radian (the bar).
constexpr double kAgreement = 1e-12;
// Full solves stop at this tip error, metres.
constexpr double kSolveTolerance = 1e-9;
constexpr int kSolveMaxIterations = 1000;
// The drag the dls_step benchmark applies: the target circles the seed tip with this radius
// (metres), advancing this many radians per step, so every step has work to do.
constexpr double kDragRadius = 0.01;
constexpr double kDragRate = 0.05;

// The drag path's offsets, computed once so the timed loops pay no sin/cos of their own.
constexpr int kDragPathLength = 1024;
const std::vector<Vec3>& drag_path() {
  static const std::vector<Vec3> path = [] {
    std::vector<Vec3> p(kDragPathLength);
    for (int i = 0; i < kDragPathLength; ++i) {
      const double a = kDragRate * i;
      p[i] = kDragRadius * Vec3(std::cos(a), 0.3 * std::sin(a), std::sin(a));
    }
    return p;
  }();
  return path;
}

Vec3 drag_target(const Vec3& centre, long i) {
  return centre + drag_path()[i % kDragPathLength];
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return a.size() == b.size() ? worst : INFINITY;
}

struct ChainPeers {
  ChainSpec spec;
  std::vector<std::unique_ptr<Peer>> peers;  // ours first
  Vec3 seed_tip{0.0};
  Vec3 goal{0.0};
};

std::vector<ChainPeers>& chains() {
  static std::vector<ChainPeers> all = [] {
    std::vector<ChainPeers> out;
    for (const ChainSpec& spec : peer_chains()) {
      ChainPeers c;
      c.spec = spec;
      c.peers.push_back(make_ours(spec));
      c.peers.push_back(make_kdl(spec));
      if (auto p = make_pinocchio(spec)) c.peers.push_back(std::move(p));
      // the seed's tip, and the solve's goal: the tip at a second pose
      Peer& ours = *c.peers[0];
      ours.set_q(spec.seed);
      ours.fk();
      c.seed_tip = ours.tip();
      ours.set_q(solve_goal_q(spec));
      ours.fk();
      c.goal = ours.tip();
      out.push_back(std::move(c));
    }
    return out;
  }();
  return all;
}

// Every peer against ours at the seed: FK, Jacobian, one DLS step, a full solve.
bool cross_check() {
  bool ok = true;
  for (ChainPeers& c : chains()) {
    Peer& ours = *c.peers[0];
    ours.set_q(c.spec.seed);
    ours.jacobian();
    const Vec3 tip = ours.tip();
    const std::vector<double> jac = ours.jacobian_rows();
    ours.set_q(c.spec.seed);
    ours.dls_step(drag_target(c.seed_tip, 1));
    const std::vector<double> stepped = ours.q();
    for (std::size_t i = 1; i < c.peers.size(); ++i) {
      Peer& peer = *c.peers[i];
      const auto report = [&](const char* what, double diff, double bar) {
        const bool good = diff <= bar;
        std::printf("check %-9s %-9s %-9s %s %.3g %s\n", c.spec.name.c_str(),
                    peer.library().c_str(), what,
                    std::strcmp(what, "solve") == 0 ? "tip error" : "max difference to ours", diff,
                    good ? "ok" : "FAILED");
        ok = ok && good;
      };
      peer.set_q(c.spec.seed);
      peer.fk();
      report("fk", norm(peer.tip() - tip), kAgreement);
      peer.jacobian();
      report("jacobian", max_difference(peer.jacobian_rows(), jac), kAgreement);
      peer.set_q(c.spec.seed);
      peer.dls_step(drag_target(c.seed_tip, 1));
      report("dls_step", max_difference(peer.q(), stepped), kAgreement);
      peer.set_q(c.spec.seed);
      peer.solve(c.goal, kSolveTolerance, kSolveMaxIterations);
      peer.fk();
      report("solve", norm(peer.tip() - c.goal), kSolveTolerance * 1.01);
    }
    ours.set_q(c.spec.seed);
    ours.solve(c.goal, kSolveTolerance, kSolveMaxIterations);
    ours.fk();
    const double miss = norm(ours.tip() - c.goal);
    std::printf("check %-9s %-9s %-9s tip error %.3g %s\n", c.spec.name.c_str(), "ours", "solve",
                miss, miss <= kSolveTolerance * 1.01 ? "ok" : "FAILED");
    ok = ok && miss <= kSolveTolerance * 1.01;
  }
  return ok;
}

// One operation on one peer, run `iterations` times (the body of both timing and counting).
void run_op(const std::string& op, ChainPeers& c, Peer& peer, long iterations, long& tick) {
  if (op == "fk") {
    for (long i = 0; i < iterations; ++i) peer.fk();
  } else if (op == "jacobian") {
    for (long i = 0; i < iterations; ++i) peer.jacobian();
  } else if (op == "dls_step") {
    for (long i = 0; i < iterations; ++i) peer.dls_step(drag_target(c.seed_tip, ++tick));
  } else if (op == "solve") {
    for (long i = 0; i < iterations; ++i) {
      peer.set_q(c.spec.seed);
      peer.solve(c.goal, kSolveTolerance, kSolveMaxIterations);
    }
  }
}

const char* const kOps[] = {"fk", "jacobian", "dls_step", "solve"};

void register_chain_benchmarks() {
  for (const char* op : kOps)
    for (ChainPeers& c : chains())
      for (auto& peer : c.peers) {
        Peer* p = peer.get();
        ChainPeers* cp = &c;
        const std::string name = std::string(op) + "/" + c.spec.name + "/" + p->library();
        benchmark::RegisterBenchmark(name.c_str(), [op, cp, p](benchmark::State& state) {
          p->set_q(cp->spec.seed);
          p->fk();
          long tick = 0;
          for (auto _ : state) run_op(op, *cp, *p, 1, tick);
          benchmark::ClobberMemory();
        });
      }
}

// ---- the bundled hand and humanoid: ours only, 5 pins on leaf links (+ COM for the humanoid) ----

struct ModelCase {
  std::string name;  // hand, humanoid
  std::unique_ptr<Model> model;
  std::unique_ptr<Pose> pose;
  std::unique_ptr<DlsSolver> solver;
  std::vector<Vec3> rest_targets;  // the pins' points at the rest pose
  std::vector<Vec3> goal_targets;  // ... and at a second pose, the full solve's reachable goal
  Vec3 goal_com{0.0};
};

// The full solve's goal pose: every DOF moved by a fixed small amount (within limits).
std::vector<double> model_goal_q(const Skeleton& s) {
  std::vector<double> q(static_cast<std::size_t>(s.dof_count()));
  for (int k = 0; k < s.dof_count(); ++k) q[k] = 0.15 * std::sin(1.3 * k + 0.5);
  clamp_to_limits(s, q);
  return q;
}

std::vector<ModelCase>& model_cases() {
  static std::vector<ModelCase> all = [] {
    std::vector<ModelCase> out;
    for (const char* name : {"hand", "humanoid"}) {
      Result<Model> m = load_model(std::string(MARIONETTE_MODELS_DIR) + "/" + name + ".model");
      if (!m) {
        std::printf("note: %s (skipping the %s benchmarks)\n", m.error().c_str(), name);
        continue;
      }
      ModelCase c;
      c.name = name;
      c.model = std::make_unique<Model>(std::move(m).value());
      const Skeleton& s = c.model->skeleton;
      c.pose = std::make_unique<Pose>(s);
      c.solver = std::make_unique<DlsSolver>(s);
      c.solver->settings().damping = c.model->damping;
      // pins on up to 5 leaf links (fingertips; hands, feet and head), at their centres of mass
      for (int i = s.link_count() - 1; i >= 0 && c.solver->constraints().pins.size() < 5; --i)
        if (s.children(i).empty()) {
          const Vec3 p = s.link(i).com_body;
          c.solver->constraints().pins.push_back({i, p, point_world(*c.pose, i, p)});
          c.rest_targets.push_back(point_world(*c.pose, i, p));
        }
      Pose goal(s);
      goal.q = model_goal_q(s);
      forward_kinematics(s, goal);
      for (const Pin& pin : c.solver->constraints().pins)
        c.goal_targets.push_back(point_world(goal, pin.link, pin.p_body));
      c.goal_com = center_of_mass(s, goal);
      if (std::string(name) == "humanoid") {
        const Vec3 com = center_of_mass(s, *c.pose);
        c.solver->constraints().com = {true, com.x, com.y};
      }
      out.push_back(std::move(c));
    }
    return out;
  }();
  return all;
}

void run_model_op(const std::string& op, ModelCase& c, long iterations, long& tick) {
  const Skeleton& s = c.model->skeleton;
  if (op == "fk") {
    for (long i = 0; i < iterations; ++i) forward_kinematics(s, *c.pose);
  } else if (op == "dls_step") {
    for (long i = 0; i < iterations; ++i) {
      // drag the first pin (a fingertip or a hand) on a circle; the others hold
      c.solver->constraints().pins[0].target = drag_target(c.rest_targets[0], ++tick);
      c.solver->step(*c.pose);
    }
  } else if (op == "solve") {
    // from the rest pose to where the pins (and the COM) are at the goal pose
    Constraints& k = c.solver->constraints();
    for (std::size_t p = 0; p < k.pins.size(); ++p) k.pins[p].target = c.goal_targets[p];
    if (k.com.enabled) k.com.x = c.goal_com.x, k.com.y = c.goal_com.y;
    for (long i = 0; i < iterations; ++i) {
      c.pose->q.assign(c.pose->q.size(), 0.0);
      forward_kinematics(s, *c.pose);
      c.solver->solve(*c.pose);
    }
    for (std::size_t p = 0; p < k.pins.size(); ++p) k.pins[p].target = c.rest_targets[p];
    if (k.com.enabled) {
      const Pose rest(s);
      const Vec3 com = center_of_mass(s, rest);
      k.com.x = com.x, k.com.y = com.y;
    }
  }
}

void register_model_benchmarks() {
  for (const char* op : {"fk", "dls_step", "solve"})
    for (ModelCase& c : model_cases()) {
      ModelCase* cp = &c;
      const std::string name = std::string(op) + "/" + c.name + "/ours";
      benchmark::RegisterBenchmark(name.c_str(), [op, cp](benchmark::State& state) {
        long tick = 0;
        for (auto _ : state) run_model_op(op, *cp, 1, tick);
      });
    }
}

// --count OP CHAIN LIB N: the operation N times with callgrind instrumentation around it only
int count_mode(const std::string& op, const std::string& chain, const std::string& lib, long n) {
  long tick = 0;
  for (ChainPeers& c : chains()) {
    if (c.spec.name != chain) continue;
    for (auto& peer : c.peers) {
      if (peer->library() != lib) continue;
      peer->set_q(c.spec.seed);
      peer->fk();
      run_op(op, c, *peer, 1, tick);  // warm-up: workspaces sized
      CALLGRIND_START_INSTRUMENTATION;
      run_op(op, c, *peer, n, tick);
      CALLGRIND_STOP_INSTRUMENTATION;
      return 0;
    }
  }
  for (ModelCase& c : model_cases()) {
    if (c.name != chain || lib != "ours") continue;
    run_model_op(op, c, 1, tick);
    CALLGRIND_START_INSTRUMENTATION;
    run_model_op(op, c, n, tick);
    CALLGRIND_STOP_INSTRUMENTATION;
    return 0;
  }
  std::fprintf(stderr, "marionette_bench: no %s/%s/%s to count\n", op.c_str(), chain.c_str(),
               lib.c_str());
  return 2;
}

}  // namespace
}  // namespace marionette::bench

int main(int argc, char** argv) {
  using namespace marionette::bench;
  if (argc == 6 && std::strcmp(argv[1], "--count") == 0)
    return count_mode(argv[2], argv[3], argv[4], std::atol(argv[5]));
  if (!make_pinocchio(peer_chains()[0]))
    std::printf(
        "note: built without Pinocchio (run bench/install_pinocchio.sh, then reconfigure)\n");
  if (!cross_check()) {
    std::fprintf(stderr,
                 "marionette_bench: a peer disagrees with Marionette; no timing reported\n");
    return 1;
  }
  if (argc == 2 && std::strcmp(argv[1], "--check") == 0) return 0;
  register_chain_benchmarks();
  register_model_benchmarks();
#ifdef MARIONETTE_PINOCCHIO_VERSION
  benchmark::AddCustomContext("pinocchio", MARIONETTE_PINOCCHIO_VERSION);  // RESULTS.md names it
#endif
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
