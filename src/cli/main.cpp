// marionette: one executable, subcommands. Without a subcommand it opens the posing window (when
// built with the window layer and a display is available).
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "command.hpp"

namespace marionette::cli {

Command fk_command();
Command solve_command();

const std::vector<Command>& all_commands() {
  static const std::vector<Command> commands = {fk_command(), solve_command()};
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
      "usage: marionette [COMMAND] [options]\n\n"
      "commands:\n";
  for (const Command& c : all_commands()) {
    out += "  " + c.name + std::string(c.name.size() < 10 ? 10 - c.name.size() : 1, ' ') +
           c.summary + "\n";
  }
  out += "\n'marionette COMMAND --help' lists a command's options.\n";
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cout << main_help();
    return kExitOk;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << main_help();
    return kExitOk;
  }
  for (const Command& c : all_commands()) {
    if (c.name != args[0]) continue;
    std::vector<std::string> rest(args.begin() + 1, args.end());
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
  std::cerr << "marionette: unknown command '" << args[0] << "' (see 'marionette --help')\n";
  return kExitBadInput;
}

}  // namespace marionette::cli

int main(int argc, char** argv) {
  return marionette::cli::main(argc, argv);
}
