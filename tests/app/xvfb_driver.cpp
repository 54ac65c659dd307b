// The real-window tests' driver (xvfb_driver.hpp): a shell script, run by xvfb-run, that waits for
// the X server, starts the window, waits for it to show (or die), runs the test's xdotool lines
// and waits for the window to quit.
#include "xvfb_driver.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "environment_skip.hpp"
#include "marionette/formats/file_io.hpp"

namespace marionette::test {

bool have_program(const char* program) {
  return run_command(std::string("command -v ") + program).exit_code == 0;
}

std::string xdotool_pixel(const Vec2& p) {
  return std::to_string(static_cast<int>(p.x)) + " " + std::to_string(static_cast<int>(p.y));
}

Vec3 json_vec3(const Json& v) {
  const std::vector<double> n = v.get<std::vector<double>>();
  return {n.at(0), n.at(1), n.at(2)};
}

void XvfbWindowTest::SetUp() {
  if (!have_program("xvfb-run") || !have_program("xdotool"))
    MARIONETTE_SKIP()
        << "xvfb-run or xdotool is not installed (apt-get install xvfb xauth xdotool): "
           "the real-window tests need them";
  dir_ = make_temp_dir(tag_);
}

void XvfbWindowTest::TearDown() {
  if (!dir_.empty() && !HasFailure()) std::filesystem::remove_all(dir_);
}

CommandResult XvfbWindowTest::run_window(const std::string& args,
                                         const std::string& actions) const {
  const std::string script = dir_ + "/drive.sh";
  // xvfb-run can hand over before its server takes connections: wait until it does
  std::ofstream(script) << "#!/bin/sh\n"
                           "for i in $(seq 1 100); do\n"
                           "  xdotool getdisplaygeometry >/dev/null 2>&1 && break\n"
                           "  sleep 0.1\n"
                           "done\n"
                        << marionette_exe() << " window " << args << " >" << dir_ << "/app.out 2>"
                        << dir_ << "/app.err &\n"
                        << "PID=$!\n"
                           "WID=''\n"
                           "for i in $(seq 1 600); do\n"
                           "  WID=$(xdotool search --name '^Marionette' 2>/dev/null | head -n 1)\n"
                           "  [ -n \"$WID\" ] && break\n"
                           "  kill -0 $PID 2>/dev/null || { echo 'the window died:'; cat "
                        << dir_
                        << "/app.err; exit 3; }\n"
                           "  sleep 0.1\n"
                           "done\n"
                           "[ -n \"$WID\" ] || { kill $PID; echo 'no window'; exit 4; }\n"
                           "sleep 1.5\n"
                        << actions
                        << "wait $PID\n"
                           "echo \"exit=$?\"\n";
  // -noreset: Xvfb would otherwise reset when its last client (the readiness probe above)
  // leaves, and the window could connect during the reset and find no display
  // a server number of our own (-a moves on from it if taken), away from other users' :99
  const int server = 100 + static_cast<int>((getpid() + server_offset_) % 800);
  return run_command("xvfb-run -a -n " + std::to_string(server) +
                     " -s '-screen 0 1024x768x24 -noreset' sh " + script);
}

std::string XvfbWindowTest::app_errors() const {
  Result<std::string> text = read_file(dir_ + "/app.err");
  return text.ok() ? *text : "";
}

std::optional<WindowStateFile> XvfbWindowTest::read_state(const std::string& path) {
  Result<std::string> text = read_file(path);
  if (!text.ok()) {
    ADD_FAILURE() << text.error();
    return std::nullopt;
  }
  std::optional<Json> json = parse_json(*text);
  if (!json) {
    ADD_FAILURE() << "the state file is not JSON:\n" << *text;
    return std::nullopt;
  }
  return WindowStateFile{*text, std::move(*json)};
}

}  // namespace marionette::test
