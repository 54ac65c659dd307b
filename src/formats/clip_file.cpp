// The .clip text format: parser and writer. The format itself is documented in docs/clips.md.
#include "marionette/formats/clip_file.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include "marionette/formats/file_io.hpp"
#include "marionette/formats/text.hpp"

namespace marionette {
namespace {

// The only format version so far.
constexpr int kFormatVersion = 1;
constexpr std::string_view kMagic = "marionette-clip";

std::string in_quotes(std::string_view s) {
  return quoted(s);
}

// A DOF name the format can hold: one token, no comment sign, valid UTF-8.
bool is_writable_name(std::string_view name) {
  if (name.empty() || !is_valid_utf8(name)) return false;
  for (char c : name)
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '#') return false;
  return true;
}

class Parser {
 public:
  Parser(std::string_view text, std::string_view file, const Skeleton* skeleton)
      : text_(skip_byte_order_mark(text)), file_(file), skeleton_(skeleton) {}

  Result<Clip> run() {
    if (!for_each_line(text_, line_, [this](std::string_view line) { return parse_line(line); }))
      return make_error(error_);
    if (!finish()) return make_error(error_);
    return std::move(clip_);
  }

 private:
  bool fail(const std::string& what) {
    error_ = std::string(file_) + ":" + std::to_string(line_) + ": " + what;
    return false;
  }

  // a header line may appear once, before the first key
  bool header_once(std::string_view key) {
    if (keys_seen_) return fail(in_quotes(key) + " must come before the first key");
    const auto [it, fresh] = header_line_.emplace(std::string(key), line_);
    if (!fresh)
      return fail(in_quotes(key) + " given twice (first at line " + std::to_string(it->second) +
                  ")");
    return true;
  }

  bool parse_line(std::string_view line) {
    tok_ = split_tokens(line);
    if (tok_.empty()) return true;
    const std::string_view key = tok_[0];

    // the first line says what the file is
    if (!magic_seen_) {
      if (key != kMagic)
        return fail("expected 'marionette-clip 1' as the first line, got " + in_quotes(key));
      if (tok_.size() != 2 || parse_count(tok_[1]) != kFormatVersion)
        return fail("unsupported clip format version " + in_quotes(tok_.size() > 1 ? tok_[1] : "") +
                    ", expected " + std::to_string(kFormatVersion));
      magic_seen_ = true;
      return true;
    }
    if (key == kMagic) return fail("'marionette-clip' may only be the first line");
    if (key == "model") {
      if (!header_once(key)) return false;
      // the name is the rest of the line, comments stripped (it may be empty)
      if (tok_.size() > 1) {
        const std::size_t start = static_cast<std::size_t>(tok_[1].data() - line.data());
        const std::size_t stop =
            static_cast<std::size_t>(tok_.back().data() + tok_.back().size() - line.data());
        clip_.model = std::string(line.substr(start, stop - start));
      }
      if (!is_valid_utf8(clip_.model)) return fail("model name is not valid UTF-8");
      return true;
    }
    if (key == "end") {
      if (!header_once(key)) return false;
      if (tok_.size() != 2 || (tok_[1] != "clamp" && tok_[1] != "loop"))
        return fail("expected 'clamp' or 'loop' after 'end', got " +
                    in_quotes(tok_.size() > 1 ? tok_[1] : ""));
      clip_.end = tok_[1] == "loop" ? ClipEnd::kLoop : ClipEnd::kClamp;
      return true;
    }
    if (key == "dofs") return parse_dofs();
    if (key == "key") return parse_key();
    return fail("unknown keyword " + in_quotes(key) + " (expected one of: model, end, dofs, key)");
  }

  bool parse_dofs() {
    if (!header_once("dofs")) return false;
    std::map<std::string_view, std::size_t> seen;
    for (std::size_t i = 1; i < tok_.size(); ++i) {
      if (!is_valid_utf8(tok_[i])) return fail("DOF name " + std::to_string(i) + " is not UTF-8");
      if (!seen.emplace(tok_[i], i).second)
        return fail("DOF name " + in_quotes(tok_[i]) + " appears twice");
      clip_.dof_names.emplace_back(tok_[i]);
    }
    if (skeleton_) {
      // only the header so far: check_clip compares the DOF layout
      Clip header;
      header.dof_names = clip_.dof_names;
      const Result<void> fits = check_clip(header, *skeleton_);
      if (!fits) return fail(fits.error());
    }
    return true;
  }

  bool parse_key() {
    if (header_line_.count("model") == 0)
      return fail("expected a 'model' line before the first key");
    if (header_line_.count("dofs") == 0)
      return fail("expected a 'dofs' line (the DOF names) before the first key");
    keys_seen_ = true;
    const std::size_t dofs = clip_.dof_names.size();
    if (tok_.size() != dofs + 2)
      return fail("expected " + std::to_string(dofs + 1) + " numbers after 'key' (the time, then " +
                  std::to_string(dofs) + " values, one per DOF), got " +
                  std::to_string(tok_.size() - 1));
    ClipKey k;
    k.q.resize(dofs);
    for (std::size_t i = 1; i < tok_.size(); ++i) {
      const auto v = parse_number(tok_[i]);
      if (!v || !within_file_range(*v))
        return fail(
            "expected a number for " +
            (i == 1 ? std::string("the key's time") : "DOF " + in_quotes(clip_.dof_names[i - 2])) +
            ", got " + in_quotes(tok_[i]) +
            (v ? " (numbers in clip files are " + std::string(kFileNumberRange) + ")" : ""));
      (i == 1 ? k.time : k.q[i - 2]) = *v;
    }
    if (!clip_.keys.empty() && !(k.time > clip_.keys.back().time))
      return fail("key time " + in_quotes(tok_[1]) + " is not after the previous key's " +
                  format_number(clip_.keys.back().time) + " (times must increase)");
    clip_.keys.push_back(std::move(k));
    return true;
  }

  bool finish() {
    if (!magic_seen_) return fail("expected 'marionette-clip 1' as the first line, got nothing");
    if (header_line_.count("model") == 0) return fail("expected a 'model' line");
    if (header_line_.count("dofs") == 0) return fail("expected a 'dofs' line (the DOF names)");
    return true;
  }

  std::string_view text_, file_;
  const Skeleton* skeleton_;
  int line_ = 0;
  std::vector<std::string_view> tok_;
  std::string error_;
  bool magic_seen_ = false;
  bool keys_seen_ = false;
  std::map<std::string, int> header_line_;  // header keyword -> its line
  Clip clip_;
};

}  // namespace

Result<Clip> parse_clip(std::string_view text, std::string_view file_name,
                        const Skeleton* skeleton) {
  return Parser(text, file_name, skeleton).run();
}

std::string format_clip(const Clip& clip) {
  std::ostringstream out;
  out << kMagic << ' ' << kFormatVersion << "\n";
  out << "model " << clip.model << "\n";
  out << "end " << clip_end_name(clip.end) << "\n";
  out << "# time, then";
  if (clip.dof_names.empty()) out << " no values (the model has no DOF)";
  out << "\ndofs";
  for (const std::string& name : clip.dof_names) out << ' ' << name;
  out << "\n";
  for (const ClipKey& k : clip.keys) {
    out << "key " << format_number(k.time);
    for (double v : k.q) out << ' ' << format_number(v);
    out << "\n";
  }
  return out.str();
}

Result<Clip> load_clip_file(const std::filesystem::path& path, const Skeleton* skeleton) {
  Result<std::string> text = read_file(path);
  if (!text) return make_error(text.error());
  return parse_clip(*text, path.string(), skeleton);
}

Result<void> save_clip_file(const Clip& clip, const std::filesystem::path& path) {
  // refuse what would not read back rather than write it
  const std::string where = path.string() + ": ";
  if (clip.model.find_first_of("\n\r#") != std::string::npos || !is_valid_utf8(clip.model))
    return make_error(where + "model name " + in_quotes(clip.model) +
                      " cannot be written (a line break, '#' or invalid UTF-8)");
  for (const std::string& name : clip.dof_names)
    if (!is_writable_name(name))
      return make_error(where + "DOF name " + in_quotes(name) +
                        " cannot be written (it must be one word without '#')");
  for (std::size_t i = 0; i < clip.keys.size(); ++i) {
    const ClipKey& k = clip.keys[i];
    const std::string which = where + "key " + std::to_string(i);
    if (k.q.size() != clip.dof_names.size())
      return make_error(which + " has " + std::to_string(k.q.size()) + " values, expected " +
                        std::to_string(clip.dof_names.size()));
    if (!std::isfinite(k.time) || (i > 0 && !(k.time > clip.keys[i - 1].time)))
      return make_error(which + ": times must be finite and increase");
    for (double v : k.q)
      if (!std::isfinite(v)) return make_error(which + ": values must be finite");
  }
  return write_file_atomic(path, format_clip(clip));
}

}  // namespace marionette
