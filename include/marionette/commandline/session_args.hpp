// The options the posing window and `marionette render` share, so both set up the same state
// from the same command line: the character, its pose and pins, the mode, camera and size.
#pragma once

#include <string_view>
#include <vector>

#include "marionette/commandline/options.hpp"
#include "marionette/numerics/result.hpp"
#include "marionette/session/posing_session.hpp"

namespace marionette::cli {

// Image or window size limits, pixels.
constexpr int kMinViewportSide = 16;
constexpr int kMaxViewportSide = 8192;

// --model, --q, --time, --pin, --mode, --camera, --size, --com, --skin, --links, --package-path,
// --animation. With model_required false a
// missing --model means the character on number key 1 (models/bundled.list).
std::vector<OptionSpec> session_options(bool model_required);

// "WxH", each side within [kMinViewportSide, kMaxViewportSide].
Result<Viewport> parse_size(std::string_view text);

// The session the options describe, with the bundled list for the number keys. Errors are one
// line naming the option (or the model file and line). Order of effect: model, size, mode, --time
// (forward mode), --q, pins, --camera (else the default framing), --com, --skin or --links.
Result<PosingSession> session_from_args(const ParsedArgs& args, const Viewport& default_size);

}  // namespace marionette::cli
