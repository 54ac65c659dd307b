// Command-line options of the marionette subcommands: "--name value", "--flag", repeatable ones.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "marionette/numerics/result.hpp"

namespace marionette::cli {

struct OptionSpec {
  std::string name;        // without the dashes: "model"
  std::string value_name;  // "FILE"; empty for a flag
  std::string help;
  bool repeatable = false;
  bool required = false;
};

class ParsedArgs {
 public:
  bool has(std::string_view name) const { return values_.count(std::string(name)) != 0; }
  // the value of a single-valued option, if given
  std::optional<std::string> get(std::string_view name) const;
  // every value of a repeatable option, in order
  std::vector<std::string> all(std::string_view name) const;

 private:
  friend Result<ParsedArgs> parse_args(const std::vector<std::string>&,
                                       const std::vector<OptionSpec>&, std::string_view);
  std::map<std::string, std::vector<std::string>, std::less<>> values_;
};

// Parses args (after the subcommand name). Errors are one line naming the option, e.g.
// "marionette fk: unknown option '--foo' (see 'marionette fk --help')".
Result<ParsedArgs> parse_args(const std::vector<std::string>& args,
                              const std::vector<OptionSpec>& specs, std::string_view command);

// The options part of a --help text, one option per line, aligned.
std::string format_options(const std::vector<OptionSpec>& specs);

}  // namespace marionette::cli
