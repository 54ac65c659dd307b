#include "marionette/commandline/options.hpp"

#include <algorithm>

#include "marionette/formats/text.hpp"

namespace marionette::cli {

std::optional<std::string> ParsedArgs::get(std::string_view name) const {
  const auto it = values_.find(name);
  if (it == values_.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

std::vector<std::string> ParsedArgs::all(std::string_view name) const {
  const auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

Result<ParsedArgs> parse_args(const std::vector<std::string>& args,
                              const std::vector<OptionSpec>& specs, std::string_view command) {
  const std::string prefix = "marionette " + std::string(command) + ": ";
  const std::string see = " (see 'marionette " + std::string(command) + " --help')";
  ParsedArgs parsed;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string arg = args[i];
    if (arg.rfind("--", 0) != 0 || arg.size() == 2)
      return make_error(prefix + "unexpected argument " + marionette::quoted(arg) + see);
    std::string name = arg.substr(2);
    std::optional<std::string> inline_value;
    if (const std::size_t eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const auto spec = std::find_if(specs.begin(), specs.end(),
                                   [&](const OptionSpec& s) { return s.name == name; });
    if (spec == specs.end())
      return make_error(prefix + "unknown option " + marionette::quoted("--" + name) + see);
    std::vector<std::string>& slot = parsed.values_[name];
    if (!slot.empty() && !spec->repeatable)
      return make_error(prefix + "option " + marionette::quoted("--" + name) + " given twice");
    if (spec->value_name.empty()) {
      if (inline_value)
        return make_error(prefix + "option " + marionette::quoted("--" + name) + " takes no value");
      slot.push_back("");
      continue;
    }
    if (inline_value) {
      slot.push_back(*inline_value);
    } else {
      if (i + 1 >= args.size())
        return make_error(prefix + "option " + marionette::quoted("--" + name) + " needs a value " +
                          spec->value_name);
      slot.push_back(args[++i]);
    }
  }
  for (const OptionSpec& s : specs)
    if (s.required && !parsed.has(s.name))
      return make_error(prefix + "missing required option " +
                        marionette::quoted("--" + s.name + " " + s.value_name) + see);
  return parsed;
}

std::string format_options(const std::vector<OptionSpec>& specs) {
  std::vector<std::string> left;
  std::size_t width = 0;
  for (const OptionSpec& s : specs) {
    std::string l = "  --" + s.name + (s.value_name.empty() ? "" : " " + s.value_name);
    width = std::max(width, l.size());
    left.push_back(std::move(l));
  }
  std::string out;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    out += left[i] + std::string(width + 2 - left[i].size(), ' ') + specs[i].help;
    if (specs[i].required) out += " (required)";
    if (specs[i].repeatable) out += " (repeatable)";
    out += '\n';
  }
  return out;
}

}  // namespace marionette::cli
