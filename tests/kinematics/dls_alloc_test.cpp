// The IK step allocates nothing after its first call: counted by replacing global operator new.
// On each path of the step: several pins with the centre of mass, one pin alone, and joints held
// at their limits.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "marionette/kinematics/dls.hpp"
#include "test_models.hpp"

// GCC cannot see that the replacement new and delete below are a matched pair.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace marionette {
namespace {

TEST(DlsAllocation, StepAllocatesNothingAfterWarmUp) {
  for (const char* file : {"arm2.model", "chain10.model"}) {
    const Model m = test::load_bundled(file);
    const Skeleton& s = m.skeleton;
    DlsSolver solver(s);
    const int tip = s.link_count() - 1;
    solver.constraints().pins.push_back({tip, {0, 0, 0}, {0.3, 0, 0.9}});
    solver.constraints().pins.push_back({1, {0, 0, 0}, {0.0, 0, 0.5}});
    solver.constraints().com = {true, 0.05, 0.0};
    Pose pose(s);
    solver.step(pose);  // warm-up sizes the workspace
    const long before = g_allocations.load();
    for (int i = 0; i < 100; ++i) {
      solver.constraints().pins[0].target.x += 0.01;  // a drag
      solver.step(pose);
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << file;
  }
}

TEST(DlsAllocation, OnePinAllocatesNothingAfterWarmUp) {
  for (const char* file : {"arm2.model", "chain10.model", "hand.model", "humanoid.model"}) {
    const Model m = test::load_bundled(file);
    const Skeleton& s = m.skeleton;
    DlsSolver solver(s);
    solver.constraints().pins.push_back({s.link_count() - 1, {0, 0, 0}, {0.2, 0.1, 0.6}});
    Pose pose(s);
    solver.step(pose);
    const long before = g_allocations.load();
    for (int i = 0; i < 100; ++i) {
      solver.constraints().pins[0].target.y += 0.005;
      solver.step(pose);
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << file;
  }
}

TEST(DlsAllocation, JointsAtTheirLimitsAllocateNothingAfterWarmUp) {
  // the humanoid's hand pulled far out of reach: its arm's joints run into their limits and are
  // held there while the others move
  const Model m = test::load_bundled("humanoid.model");
  const Skeleton& s = m.skeleton;
  DlsSolver solver(s);
  const int tip = s.link_count() - 1;
  const Vec3 far = Vec3(5.0, -5.0, 5.0) * s.characteristic_length();
  solver.constraints().pins.push_back({tip, {0, 0, 0}, far});
  Pose pose(s);
  for (int i = 0; i < 3; ++i) solver.step(pose);
  const long before = g_allocations.load();
  for (int i = 0; i < 200; ++i) {
    solver.constraints().pins[0].target.z += 0.01;
    solver.step(pose);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  int at_limit = 0;
  for (int k = 0; k < s.dof_count(); ++k)
    at_limit +=
        s.has_limits(k) && (pose.q[k] <= s.lower(k) + 1e-9 || pose.q[k] >= s.upper(k) - 1e-9);
  EXPECT_GT(at_limit, 0) << "no joint reached a limit: the limit path was not taken";
}

TEST(DlsAllocation, HeldAndPulledStepAllocatesNothingAfterWarmUp) {
  // the two-level path (held feet, a pulled hand), with the rest pull and the joint limits
  const Model m = test::load_bundled("humanoid.model");
  const Skeleton& s = m.skeleton;
  DlsSolver solver(s);
  solver.settings().rest_pull = 0.05;
  Pose pose(s);
  for (const char* foot : {"left_foot", "right_foot"}) {
    const int link = s.find_link(foot);
    solver.constraints().pins.push_back(
        {link, {0, -0.07, -0.075}, point_world(pose, link, {0, -0.07, -0.075}), 1.0, true});
  }
  const int hand = s.find_link("left_hand");
  solver.constraints().pins.push_back({hand, {0, 0, -0.1}, {0.6, -0.2, 2.6}});  // out of reach
  solver.step(pose);  // warm-up sizes the workspace
  const long before = g_allocations.load();
  for (int i = 0; i < 100; ++i) {
    solver.constraints().pins[2].target.x += 0.01;  // a drag
    solver.step(pose);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace marionette
