// A URDF robot's link frames at the interface (link_frames.hpp), run as a user would: fk --json's
// world transforms against an FK built from the URDF XML alone (tests/tools/urdf_fk.py: origins,
// rpy, axes, as tf, KDL and Pinocchio's oMf compute it), and --pin body points and --orient
// rotations given in the link frames.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "json.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

using test::marionette_exe;
using test::run_command;

const std::string kFk =
    "python3 " + std::string(MARIONETTE_SOURCE_DIR) + "/tests/tools/urdf_fk.py ";

test::Json json_of(const std::string& command) {
  const test::CommandResult r = run_command(command);
  EXPECT_EQ(r.exit_code, 0) << command << "\n" << r.err;
  const auto j = test::parse_json(r.out);
  EXPECT_TRUE(j.has_value()) << command << "\n" << r.out;
  return j ? *j : test::Json{};
}

std::string list(const std::vector<double>& v) {
  std::string s;
  char number[32];
  for (double x : v) {
    std::snprintf(number, sizeof number, "%.17g", x);
    s += (s.empty() ? "" : ",") + std::string(number);
  }
  return s;
}

// {"joint": q, ...} for the reference, from fk's joint list (1-DOF joints only in a URDF).
std::string reference_q(const test::Json& fk, const std::vector<double>& q) {
  std::string s = "'{";
  for (const test::Json& j : fk.at("joints")) {
    if (j.at("axis").is_null()) continue;
    s += (s.size() > 2 ? ", " : "") + std::string("\"") + j.at("name").get<std::string>() +
         "\": " + std::to_string(q[static_cast<std::size_t>(j.at("dof").get<double>())]);
  }
  return s + "}'";
}

// Random joint values within the limits (fk with --q takes them; std::to_string keeps 6 digits,
// so the values are rounded to 6 digits before both sides see them).
std::vector<double> random_q(std::size_t n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::vector<double> q(n);
  for (double& v : q) v = std::round(u(rng) * 1e6) / 1e6;
  return q;
}

TEST(UrdfLinkFrames, FkWorldIsTheUrdfLinkFrame) {
  std::mt19937 rng(20);
  for (const std::string name : {"panda_like.urdf", "ur5_like.urdf", "meshed_arm.urdf"}) {
    const std::string urdf = test::models_dir() + "/" + name;
    const test::Json rest = json_of(marionette_exe() + " fk --model " + urdf + " --json");
    const std::size_t dof = static_cast<std::size_t>(rest.at("dof").get<double>());
    for (int trial = 0; trial < 5; ++trial) {
      const std::vector<double> q = random_q(dof, rng);
      const test::Json ours =
          json_of(marionette_exe() + " fk --model " + urdf + " --json --q " + list(q));
      const test::Json theirs = json_of(kFk + urdf + " " + reference_q(rest, q));
      for (const test::Json& j : ours.at("joints")) {
        const std::vector<double> a = j.at("world").get<std::vector<double>>();
        const std::vector<double> b =
            theirs[j.at("link").get<std::string>()].get<std::vector<double>>();
        ASSERT_EQ(a.size(), 16u);
        for (std::size_t k = 0; k < 16; ++k)
          EXPECT_NEAR(a[k], b[k], 1e-9)
              << name << " link " << j.at("link").get<std::string>() << " entry " << k;
      }
    }
  }
}

// The flange point 0.1 m along panda_link8's z (a tool point as a ROS user gives it) and its
// orientation: solved, then checked with the reference FK at the solution.
TEST(UrdfLinkFrames, PinAndOrientAreInTheLinkFrame) {
  const std::string urdf = test::models_dir() + "/panda_like.urdf";
  const test::Json rest = json_of(marionette_exe() + " fk --model " + urdf + " --json");
  // a reachable goal: the tool point's pose at a known q, from the reference
  const std::vector<double> goal_q = {0.3, -0.4, 0.2, -2.0, 0.1, 1.6, 0.5};
  const test::Json goal = json_of(kFk + urdf + " " + reference_q(rest, goal_q));
  const std::vector<double> m = goal.at("panda_link8").get<std::vector<double>>();  // column-major
  const double target[3] = {m[12] + 0.1 * m[8], m[13] + 0.1 * m[9], m[14] + 0.1 * m[10]};
  // its rotation as a rotation vector (angle-axis of the 3x3 block)
  const double trace = m[0] + m[5] + m[10];
  const double angle = std::acos(std::clamp((trace - 1) / 2, -1.0, 1.0));
  const double k = angle / (2 * std::sin(angle));
  const double r[3] = {k * (m[6] - m[9]), k * (m[8] - m[2]), k * (m[1] - m[4])};
  char args[512];
  std::snprintf(args, sizeof args,
                " solve --model %s --json --pin panda_link8:0,0,0.1=%.17g,%.17g,%.17g "
                "--orient panda_link8=%.17g,%.17g,%.17g --q0 0.2,-0.3,0.1,-1.8,0,1.5,0.4",
                urdf.c_str(), target[0], target[1], target[2], r[0], r[1], r[2]);
  const test::Json solved = json_of(marionette_exe() + args);
  ASSERT_TRUE(solved.at("converged").get<bool>()) << solved.at("residual").get<double>();
  // the reference at the solution: the tool point on target, the flange frame turned as asked
  const test::Json at =
      json_of(kFk + urdf + " " + reference_q(rest, solved.at("q").get<std::vector<double>>()));
  const std::vector<double> s = at.at("panda_link8").get<std::vector<double>>();
  EXPECT_NEAR(s[12] + 0.1 * s[8], target[0], 1e-6);
  EXPECT_NEAR(s[13] + 0.1 * s[9], target[1], 1e-6);
  EXPECT_NEAR(s[14] + 0.1 * s[10], target[2], 1e-6);
  for (int c = 0; c < 3; ++c)
    for (int row = 0; row < 3; ++row) EXPECT_NEAR(s[4 * c + row], m[4 * c + row], 1e-6);
  // the reached point the command prints is the same one
  const std::vector<double> reached = solved.at("pins")[0].at("reached").get<std::vector<double>>();
  EXPECT_NEAR(reached[2], target[2], 1e-6);
}

}  // namespace
}  // namespace marionette
