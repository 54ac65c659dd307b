// marionette: one executable, subcommands. Without a subcommand it opens the posing window (when
// built with the window layer and a display is available).
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "marionette/commandline/command.hpp"

namespace marionette::cli {

Command fk_command();
Command solve_command();
Command export_bvh_command();
Command export_gltf_command();
Command compare_command();
Command damping_study_command();
Command ik_protocol_command();
#ifdef MARIONETTE_HAVE_HEADLESS
// src/headless: offscreen frames (OSMesa)
Command render_command();
Command record_command();
Command demo_command();
int render_demo(const std::filesystem::path& path, std::ostream& out, std::ostream& err);
std::filesystem::path default_demo_path();
#endif
#ifdef MARIONETTE_HAVE_WINDOW
// src/app: the posing window (GLFW)
Command window_command();
bool window_available(std::string& why);
#endif

const std::vector<Command>& all_commands() {
  static const std::vector<Command> commands = {
#ifdef MARIONETTE_HAVE_WINDOW
      window_command(),
#endif
      fk_command(),      solve_command(),         export_bvh_command(),  export_gltf_command(),
      compare_command(), damping_study_command(), ik_protocol_command(),
#ifdef MARIONETTE_HAVE_HEADLESS
      render_command(),  record_command(),        demo_command(),
#endif
  };
  return commands;
}

std::string command_help(const Command& c) {
  return "usage: " + c.usage + "\n\n" + c.description + "\n\noptions:\n" +
         format_options(c.options) + "  --help" + std::string(2, ' ') + "show this help\n";
}

namespace {

std::string main_help() {
  std::string out =
      "Marionette: pose and animate articulated characters with forward and inverse kinematics.\n\n"
      "usage: marionette [COMMAND] [options]\n"
      "Without a command it opens the posing window (options as for 'window'); without a\n"
      "display it records the highlight demo to an MP4 instead.\n\n"
      "commands:\n";
  for (const Command& c : all_commands()) {
    out += "  " + c.name + std::string(c.name.size() < 10 ? 10 - c.name.size() : 1, ' ') +
           c.summary + "\n";
  }
  out += "\n'marionette COMMAND --help' lists a command's options.\n";
  return out;
}

int run_command(const Command& c, const std::vector<std::string>& rest) {
  for (const std::string& a : rest)
    if (a == "--help" || a == "-h") {
      std::cout << command_help(c);
      return kExitOk;
    }
  Result<ParsedArgs> parsed = parse_args(rest, c.options, c.name);
  if (!parsed) {
    std::cerr << parsed.error() << '\n';
    return kExitBadInput;
  }
  return c.run(*parsed, std::cout, std::cerr);
}

// No command: the posing window, or without a display (or without the window layer) the demo.
int run_default(const std::vector<std::string>& args) {
#ifdef MARIONETTE_HAVE_WINDOW
  std::string why;
  if (window_available(why)) return run_command(window_command(), args);
  // no display: the window's options are still checked (a typo is bad input either way), then
  // the demo runs without them
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") return run_command(window_command(), args);
  if (!args.empty()) {
    Result<ParsedArgs> parsed = parse_args(args, window_command().options, "window");
    if (!parsed) {
      std::cerr << parsed.error() << '\n';
      return kExitBadInput;
    }
    why += "; the window's options are ignored";
  }
#else
  const std::string why = "built without the posing window (GLFW was not found)";
  (void)args;
#endif
#ifdef MARIONETTE_HAVE_HEADLESS
  std::cout << "marionette: " << why << ": rendering the demo instead\n";
  return render_demo(default_demo_path(), std::cout, std::cerr);
#else
  std::cerr << "marionette: " << why << ", and built without the headless renderer (OSMesa)\n";
  return kExitFailure;
#endif
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h" || args[0] == "help")) {
    std::cout << main_help();
    return kExitOk;
  }
  if (args.empty() || args[0].rfind("--", 0) == 0) return run_default(args);
  for (const Command& c : all_commands())
    if (c.name == args[0]) return run_command(c, {args.begin() + 1, args.end()});
  std::cerr << "marionette: unknown command '" << args[0] << "' (see 'marionette --help')\n";
  return kExitBadInput;
}

}  // namespace marionette::cli

int main(int argc, char** argv) {
  return marionette::cli::main(argc, argv);
}
