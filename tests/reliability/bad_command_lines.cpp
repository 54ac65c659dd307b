#include "bad_command_lines.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <ostream>

#include "run_command.hpp"

namespace marionette::test {
namespace {

// A pin on arm2 that is fine but for the value under test.
const std::string kArmPin = "--model arm2 --pin forearm:0.7,0,0=0.7,0,1.8";
const std::string kCap = " (numbers are within +-1e9)";

void make_fifo(const std::string& path) {
  ::mkfifo(path.c_str(), 0600);
}
void fifo_model(const std::string& dir) {
  make_fifo(dir + "/m.model");
}
void fifo_clip(const std::string& dir) {
  make_fifo(dir + "/c.clip");
}
// a demo script whose model line names a FIFO
void fifo_in_demo(const std::string& dir) {
  make_fifo(dir + "/m.model");
  std::ofstream(dir + "/fifo.demo") << "marionette-demo 1\nmodel " << dir << "/m.model\nwait 1\n";
}
// a .model of 257 MB (sparse: it takes no disk)
void oversized_model(const std::string& dir) {
  std::ofstream(dir + "/big.model") << "joint a fixed\n  center 0 0 0\n";
  std::filesystem::resize_file(dir + "/big.model", std::uintmax_t{257} << 20);
}
// clips for arm2: one spanning 100000 s, one of a second
void long_clip(const std::string& dir) {
  std::ofstream(dir + "/long.clip")
      << "marionette-clip 1\nmodel Two-link planar arm\ndofs shoulder elbow\nkey 0 0 0\n"
         "key 100000 0.5 0.5\n";
}
// a model no DOF moves
void zero_dof_model(const std::string& dir) {
  std::ofstream(dir + "/zero.model")
      << "marionette-model 1\nname Still\njoint a fixed\n  center 0 0 0\n";
}
void short_clip(const std::string& dir) {
  std::ofstream(dir + "/arm.clip")
      << "marionette-clip 1\nmodel Two-link planar arm\ndofs shoulder elbow\nkey 0 0 0\n"
         "key 1 0.5 0.5\n";
}

// a batch of problems for arm2 whose second line is `bad`
void write_batch(const std::string& dir, const char* bad) {
  std::ofstream(dir + "/p.jsonl") << R"({"pins": [{"link": "forearm", "target": [0.7, 0, 1.8]}]})"
                                  << "\n"
                                  << bad << "\n";
}
const std::string kBatch = "solve --model arm2 --batch {DIR}/p.jsonl";

std::vector<BadCommandLine> make_cases() {
  return {
      // ---- every number a user gives is within +-1e9, as in the files (issue 17, item 3)
      {"solve_pin_target_beyond_the_cap", "solve --model arm2 --pin forearm:0,0,0=1e308,0,0",
       "marionette solve: --pin: expected a coordinate, got '1e308'" + kCap},
      {"solve_pin_point_beyond_the_cap", "solve --model arm2 --pin forearm:2e9,0,0=0,0,1",
       "marionette solve: --pin: expected a coordinate, got '2e9'" + kCap},
      {"solve_com_beyond_the_cap", "solve --model arm2 --com-xy 1e10,0",
       "marionette solve: --com-xy: expected a number, got '1e10'" + kCap},
      {"solve_orientation_beyond_the_cap", "solve --model arm2 --orient forearm=0,1e300,0",
       "marionette solve: --orient: expected a number, got '1e300'" + kCap},
      {"solve_start_beyond_the_cap", "solve " + kArmPin + " --q0 1e300,0",
       "marionette solve: --q0: expected a number, got '1e300'" + kCap},
      {"solve_weight_beyond_the_cap", "solve " + kArmPin + " --weights 1,1e300",
       "marionette solve: --weights: expected a number, got '1e300'" + kCap},
      {"solve_damping_beyond_the_cap", "solve " + kArmPin + " --damping 1e300",
       "marionette solve: --damping: expected a positive number, got '1e300'" + kCap},
      {"solve_tolerance_beyond_the_cap", "solve " + kArmPin + " --tol 1e10",
       "marionette solve: --tol: expected a positive number, got '1e10'" + kCap},
      {"solve_budget_beyond_the_cap", "solve " + kArmPin + " --budget-ms 1e300",
       "marionette solve: --budget-ms: expected milliseconds from 0 to 60000, got '1e300'" + kCap},
      {"fk_q_beyond_the_cap", "fk --model arm2 --q 1e10,0",
       "marionette fk: --q: expected a number, got '1e10'" + kCap},
      {"ik_protocol_tolerance_beyond_the_cap", "ik-protocol --model ur5_like --tol 1e300",
       "marionette ik-protocol: --tol: expected a positive number, got '1e300'" + kCap},
      {"export_bvh_fps_beyond_the_cap",
       "export-bvh --model arm2 --clip {DIR}/arm.clip --fps 1e300 --out {DIR}/o.bvh",
       "marionette export-bvh: --fps: expected a positive number of frames per second, got "
       "'1e300'" +
           kCap,
       short_clip},
      {"render_camera_beyond_the_cap", "render --model arm2 --camera 0,0,1e300 --out {DIR}/x.png",
       "marionette render: --camera: expected a number, got '1e300'" + kCap, nullptr, true},
      {"render_time_beyond_the_cap", "render --model arm2 --time 1e300 --out {DIR}/x.png",
       "marionette render: --time: expected a number of seconds, got '1e300'" + kCap, nullptr,
       true},
      {"window_autosave_beyond_the_cap", "window --autosave-seconds 1e300",
       "marionette: --autosave-seconds: expected a positive number within +-1e9, got '1e300'",
       nullptr, false, true},

      // ---- every count a user gives has a stated upper bound (item 16)
      {"solve_iterations_beyond_the_bound", "solve " + kArmPin + " --iterations 1000000000",
       "marionette solve: --iterations: expected a whole number from 1 to 1000000, got "
       "'1000000000'"},
      {"ik_protocol_samples_beyond_the_bound", "ik-protocol --model ur5_like --samples 100000000",
       "marionette ik-protocol: --samples: expected a whole number from 1 to 1000000, got "
       "'100000000'"},
      {"compare_steps_beyond_the_bound", "compare --models arm2 --steps 1000000000",
       "marionette compare: --steps: expected a whole number from 1 to 100000, got "
       "'1000000000'"},
      {"compare_warmup_beyond_the_bound", "compare --models arm2 --warmup 100001",
       "marionette compare: --warmup: expected a whole number from 0 to 100000, got '100001'"},
      {"compare_too_many_deltas",
       "compare --models arm2 --deltas " +
           [] {
             std::string d = "1e-3";
             for (int i = 0; i < 100; ++i) d += ",1e-3";
             return d;
           }(),
       "marionette compare: --deltas: at most 100 factors, got 101"},
      {"damping_study_frames_beyond_the_bound", "damping-study --models arm2 --frames 1000000000",
       "marionette damping-study: --frames: expected a whole number from 1 to 100000, got "
       "'1000000000'"},
      {"damping_study_hold_beyond_the_bound", "damping-study --models arm2 --hold 1000000000",
       "marionette damping-study: --hold: expected a whole number from 1 to 100000, got "
       "'1000000000'"},
      {"damping_study_deltas_beyond_the_bound",
       "damping-study --models arm2 --deltas 1e-3:1e-1:100000000",
       "marionette damping-study: --deltas: at most 1000 deltas, got 100000000"},
      {"record_clip_spanning_100000_seconds",
       "record --model arm2 --clip {DIR}/long.clip --frames {DIR}/frames",
       "marionette record: {DIR}/long.clip: the clip spans 100000 s; a recording lasts at most "
       "600 s",
       long_clip, true},
      {"window_frames_beyond_the_bound", "window --frames 1000000000",
       "marionette: --frames: expected a whole number from 1 to 1000000, got '1000000000'", nullptr,
       false, true},

      // ---- the chain ik-protocol and solve work on: a tip that moves (item 4; ur5.urdf's last
      // link in file order is `base`, fixed under base_link)
      {"ik_protocol_tip_no_dof_moves", "ik-protocol --model {DATA}/urdf/ur5.urdf --tip base",
       "marionette ik-protocol: --tip 'base': no DOF moves it (every joint from the root down to "
       "it is fixed)"},
      {"ik_protocol_tip_below_a_fixed_base",
       "ik-protocol --model {DATA}/urdf/ur5.urdf --base wrist_3_link --tip ee_link",
       "marionette ik-protocol: --tip 'ee_link': no DOF moves it (every joint from --base "
       "'wrist_3_link' down to it is fixed)"},
      {"ik_protocol_unknown_tip", "ik-protocol --model {DATA}/urdf/ur5.urdf --tip tool",
       "marionette ik-protocol: --tip: unknown link 'tool' (links: world, base_link, "
       "shoulder_link, upper_arm_link, forearm_link, wrist_1_link, wrist_2_link, wrist_3_link, "
       "ee_link, tool0, base)"},
      {"ik_protocol_base_not_above_tip",
       "ik-protocol --model {DATA}/urdf/ur5.urdf --base tool0 --tip ee_link",
       "marionette ik-protocol: --base 'tool0' is not above --tip 'ee_link' (the chain runs from "
       "the base link down to the tip link)"},
      {"ik_protocol_model_without_dof", "ik-protocol --model {DIR}/zero.model",
       "marionette ik-protocol: no DOF moves any link of the model: there is nothing to solve",
       zero_dof_model},
      {"solve_base_without_tip",
       "solve --model {DATA}/urdf/ur5.urdf --pin tool0:0,0,0=0.4,0.2,0.4 --base shoulder_link",
       "marionette solve: --base needs --tip (the chain runs from --base down to --tip)"},
      {"solve_tip_no_dof_moves",
       "solve --model {DATA}/urdf/ur5.urdf --pin base:0,0,0=1,1,1 --tip base",
       "marionette solve: --tip 'base': no DOF moves it (every joint from the root down to it is "
       "fixed)"},
      {"solve_fabrik_with_held_dof",
       "solve " + kArmPin + " --base upper_arm --tip forearm --solver fabrik",
       "marionette solve: --solver: fabrik: cannot hold DOF still (it moves the whole chain to the "
       "pin)"},

      // ---- solve --batch: a bad line is refused with its number before anything is solved
      {"solve_batch_line_not_json", kBatch,
       "marionette solve: {DIR}/p.jsonl:2: column 11: expected a value (an object, array, "
       "string, number, true, false or null)",
       [](const std::string& d) { write_batch(d, R"({"pins": [})"); }},
      {"solve_batch_unknown_key", kBatch,
       "marionette solve: {DIR}/p.jsonl:2: unknown key 'speed' (expected pins, orientations, "
       "com_xy, q0, hold, base, tip)",
       [](const std::string& d) {
         write_batch(d, R"({"pins": [{"link": "forearm", "target": [0.7, 0, 1.8]}], "speed": 2})");
       }},
      {"solve_batch_unknown_link", kBatch,
       "marionette solve: {DIR}/p.jsonl:2: pins[0].link: unknown link 'hand'",
       [](const std::string& d) {
         write_batch(d, R"({"pins": [{"link": "hand", "target": [0.7, 0, 1.8]}]})");
       }},
      {"solve_batch_target_beyond_the_cap", kBatch,
       "marionette solve: {DIR}/p.jsonl:2: pins[0].target: 1e+308 is not within +-1e9",
       [](const std::string& d) {
         write_batch(d, R"({"pins": [{"link": "forearm", "target": [1e308, 0, 1.8]}]})");
       }},
      {"solve_batch_unknown_held_dof", kBatch,
       "marionette solve: {DIR}/p.jsonl:2: hold: unknown DOF 'wrist'",
       [](const std::string& d) {
         write_batch(
             d, R"({"pins": [{"link": "forearm", "target": [0.7, 0, 1.8]}], "hold": ["wrist"]})");
       }},
      {"solve_batch_tip_no_dof_moves", kBatch,
       "marionette solve: {DIR}/p.jsonl:2: tip 'base': no DOF moves it (every joint from the "
       "root down to it is fixed)",
       [](const std::string& d) {
         write_batch(d,
                     R"({"pins": [{"link": "forearm", "target": [0.7, 0, 1.8]}], "tip": "base"})");
       }},
      {"solve_batch_nothing_to_solve", kBatch,
       "marionette solve: {DIR}/p.jsonl:2: nothing to solve: give pins, orientations or com_xy",
       [](const std::string& d) { write_batch(d, "{}"); }},
      {"solve_batch_fifo", "solve --model arm2 --batch {DIR}/p.jsonl",
       "marionette solve: {DIR}/p.jsonl: not a regular file (a FIFO), expected a file",
       [](const std::string& d) { make_fifo(d + "/p.jsonl"); }},
      {"solve_batch_with_a_pin_option", kBatch + " --pin forearm:0,0,0=1,1,1",
       "marionette solve: --batch: --pin belongs on each line of the file",
       [](const std::string& d) { write_batch(d, "{}"); }},
      {"solve_batch_threads_beyond_the_bound", kBatch + " --threads 1000",
       "marionette solve: --threads: expected a whole number from 1 to 256, got '1000'",
       [](const std::string& d) { write_batch(d, "{}"); }},

      // ---- inputs are regular files of at most 256 MB: nothing blocks or fills memory (item 14)
      {"fk_fifo_as_model", "fk --model {DIR}/m.model",
       "marionette fk: {DIR}/m.model: not a regular file (a FIFO), expected a file", fifo_model},
      {"fk_device_as_model", "fk --model /dev/zero",
       "marionette fk: /dev/zero: not a regular file (a character device), expected a file"},
      {"fk_model_of_257_megabytes", "fk --model {DIR}/big.model",
       "marionette fk: {DIR}/big.model: is 257 MB, more than the 256 MB an input file may have",
       oversized_model},
      {"export_bvh_fifo_as_clip", "export-bvh --model arm2 --clip {DIR}/c.clip --out {DIR}/o.bvh",
       "marionette export-bvh: {DIR}/c.clip: not a regular file (a FIFO), expected a file",
       fifo_clip},
      {"record_fifo_as_clip", "record --model arm2 --clip {DIR}/c.clip --frames {DIR}/frames",
       "marionette record: {DIR}/c.clip: not a regular file (a FIFO), expected a file", fifo_clip,
       true},
      {"record_fifo_in_a_demo_model_line", "record --demo {DIR}/fifo.demo --frames {DIR}/frames",
       "marionette record: {DIR}/fifo.demo:2: {DIR}/m.model: not a regular file (a FIFO), "
       "expected a file",
       fifo_in_demo, true},
  };
}

}  // namespace

const std::vector<BadCommandLine>& bad_command_lines() {
  static const std::vector<BadCommandLine> cases = make_cases();
  return cases;
}

void PrintTo(const BadCommandLine& c, std::ostream* out) {
  *out << c.name;
}

std::string expand(const std::string& text, const std::string& dir) {
  std::string out = text;
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{DIR}", dir},
                                   {"{MODELS}", models_dir()},
                                   {"{DATA}", test_data_dir()}})
    for (std::size_t at = out.find(key); at != std::string::npos; at = out.find(key, at))
      out.replace(at, key.size(), value), at += value.size();
  return out;
}

}  // namespace marionette::test
