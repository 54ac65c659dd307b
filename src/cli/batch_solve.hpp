// marionette solve --batch FILE [--threads N]: one problem per line (batch_problem.hpp), solved
// on every core, one JSON answer per line in input order. Private to cli.
#pragma once

#include <iosfwd>
#include <vector>

#include "marionette/commandline/options.hpp"
#include "marionette/formats/model.hpp"

namespace marionette::cli {

// The batch options' help lines, for solve's option list.
std::vector<OptionSpec> batch_options();

// Runs the batch given by args ("batch", "threads" and the solve settings) on `model`; returns
// the exit status.
int run_batch(const ParsedArgs& args, const Model& model, std::ostream& out, std::ostream& err);

}  // namespace marionette::cli
