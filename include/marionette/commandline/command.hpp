// A marionette subcommand: its name, help and the function that runs it.
//
// run() returns the process exit code: 0 when the command ran (whatever it found), 2 for bad input
// (after printing one line to err), 1 for a failure that is not the user's (also one line).
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "marionette/commandline/options.hpp"

namespace marionette::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

struct Command {
  std::string name;
  std::string summary;      // one line for 'marionette --help'
  std::string usage;        // the synopsis line
  std::string description;  // a paragraph for 'marionette NAME --help'
  std::vector<OptionSpec> options;
  std::function<int(const ParsedArgs&, std::ostream& out, std::ostream& err)> run;
};

// The full --help text of a command.
std::string command_help(const Command& command);

// Every subcommand, in the order --help lists them.
const std::vector<Command>& all_commands();

}  // namespace marionette::cli
