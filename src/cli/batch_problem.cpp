#include "batch_problem.hpp"

#include <cmath>

#include "chain.hpp"
#include "marionette/formats/json_reader.hpp"
#include "marionette/formats/link_frames.hpp"
#include "marionette/formats/text.hpp"
#include "marionette/kinematics/pose.hpp"

namespace marionette::cli {
namespace {

constexpr std::string_view kKeys = "pins, orientations, com_xy, q0, hold, base, tip";

// `count` numbers (any count when 0), each finite and within +-kMaxFileNumber.
Result<std::vector<double>> numbers(const JsonValue* v, const std::string& what,
                                    std::size_t count) {
  if (!v || v->type != JsonValue::Type::kArray)
    return make_error(what + ": expected an array of " +
                      (count ? std::to_string(count) + " numbers" : std::string("numbers")));
  if (count && v->items.size() != count)
    return make_error(what + ": expected " + std::to_string(count) + " numbers, got " +
                      std::to_string(v->items.size()));
  std::vector<double> out;
  out.reserve(v->items.size());
  for (const JsonValue& item : v->items) {
    if (item.type != JsonValue::Type::kNumber)
      return make_error(what + ": expected numbers, got " + json_type_name(item.type));
    if (!within_file_range(item.number))
      return make_error(what + ": " + format_number(item.number) + " is not " +
                        std::string(kFileNumberRange));
    out.push_back(item.number);
  }
  return out;
}

Vec3 vec3(const std::vector<double>& v) {
  return {v[0], v[1], v[2]};
}

Result<int> link_of(const JsonValue& object, const Skeleton& s, const std::string& what) {
  const JsonValue* name = object.find("link");
  if (!name || name->type != JsonValue::Type::kString)
    return make_error(what + ".link: expected a link name");
  const int link = s.find_link(name->string);
  if (link < 0) return make_error(what + ".link: unknown link " + marionette::quoted(name->string));
  return link;
}

// A constraint's optional "weight": positive, within the cap.
Result<double> weight_of(const JsonValue& object, const std::string& what) {
  const JsonValue* w = object.find("weight");
  if (!w) return 1.0;
  if (w->type != JsonValue::Type::kNumber || !(w->number > 0.0) || !within_file_range(w->number))
    return make_error(what + ".weight: expected a positive number " +
                      std::string(kFileNumberRange));
  return w->number;
}

// Every key of `object` is one of `known` (", "-separated).
Result<bool> only_keys(const JsonValue& object, std::string_view known, const std::string& what) {
  for (const auto& [key, value] : object.members) {
    bool found = false;
    for (std::size_t at = 0; at <= known.size() && !found;) {
      const std::size_t end = std::min(known.find(", ", at), known.size());
      found = known.substr(at, end - at) == key;
      at = end + 2;
    }
    if (!found)
      return make_error(what + "unknown key " + marionette::quoted(key) + " (expected " +
                        std::string(known) + ")");
  }
  return true;
}

Result<bool> read_pins(const JsonValue* list, const Model& model, Constraints& c) {
  const Skeleton& s = model.skeleton;
  if (!list) return true;
  if (list->type != JsonValue::Type::kArray) return make_error("pins: expected an array");
  for (std::size_t i = 0; i < list->items.size(); ++i) {
    const JsonValue& p = list->items[i];
    const std::string what = "pins[" + std::to_string(i) + "]";
    if (p.type != JsonValue::Type::kObject) return make_error(what + ": expected an object");
    if (auto ok = only_keys(p, "link, point, target, weight", what + ": "); !ok)
      return make_error(ok.error());
    Result<int> link = link_of(p, s, what);
    if (!link) return make_error(link.error());
    Pin pin;
    pin.link = *link;
    if (p.find("point")) {
      auto point = numbers(p.find("point"), what + ".point", 3);
      if (!point) return make_error(point.error());
      pin.p_body = body_point_from_frame(model, pin.link, vec3(*point));
    }
    auto target = numbers(p.find("target"), what + ".target", 3);
    if (!target) return make_error(target.error());
    pin.target = vec3(*target);
    Result<double> w = weight_of(p, what);
    if (!w) return make_error(w.error());
    pin.weight = *w;
    c.pins.push_back(pin);
  }
  return true;
}

Result<bool> read_orientations(const JsonValue* list, const Model& model, Constraints& c) {
  const Skeleton& s = model.skeleton;
  if (!list) return true;
  if (list->type != JsonValue::Type::kArray) return make_error("orientations: expected an array");
  for (std::size_t i = 0; i < list->items.size(); ++i) {
    const JsonValue& o = list->items[i];
    const std::string what = "orientations[" + std::to_string(i) + "]";
    if (o.type != JsonValue::Type::kObject) return make_error(what + ": expected an object");
    if (auto ok = only_keys(o, "link, rotation, weight", what + ": "); !ok)
      return make_error(ok.error());
    Result<int> link = link_of(o, s, what);
    if (!link) return make_error(link.error());
    auto r = numbers(o.find("rotation"), what + ".rotation", 3);
    if (!r) return make_error(r.error());
    Result<double> w = weight_of(o, what);
    if (!w) return make_error(w.error());
    OrientationPin pin;
    pin.link = *link;
    pin.target = body_rotation_for_frame(model, pin.link, exp_so3(vec3(*r)));
    pin.weight = *w;
    c.orientations.push_back(pin);
  }
  return true;
}

Result<bool> read_held(const JsonValue& doc, const BatchModel& m, Constraints& c) {
  const Skeleton& s = m.skeleton;
  const JsonValue* base = doc.find("base");
  const JsonValue* tip = doc.find("tip");
  for (const auto& [v, name] : {std::pair{base, "base"}, std::pair{tip, "tip"}})
    if (v && v->type != JsonValue::Type::kString)
      return make_error(std::string(name) + ": expected a link name");
  if (base && !tip) return make_error("base needs tip (the chain runs from base down to tip)");
  if (tip) {
    Result<Chain> chain =
        chain_from_args(s, base ? std::optional(base->string) : std::nullopt, tip->string, -1);
    if (!chain) {  // the keys, not the options: "tip 'base': no DOF moves it ..."
      std::string message = chain.error();
      for (std::size_t at = message.find("--"); at != std::string::npos; at = message.find("--"))
        message.erase(at, 2);
      return make_error(message);
    }
    c.held = chain->held;
  }
  const JsonValue* hold = doc.find("hold");
  if (!hold) return true;
  if (hold->type != JsonValue::Type::kArray)
    return make_error("hold: expected an array of DOF names");
  if (c.held.empty()) c.held.assign(static_cast<std::size_t>(s.dof_count()), 0);
  for (const JsonValue& name : hold->items) {
    if (name.type != JsonValue::Type::kString)
      return make_error("hold: expected DOF names, got " + std::string(json_type_name(name.type)));
    const auto it = m.dof_by_name.find(name.string);
    if (it == m.dof_by_name.end())
      return make_error("hold: unknown DOF " + marionette::quoted(name.string));
    c.held[static_cast<std::size_t>(it->second)] = 1;
  }
  return true;
}

}  // namespace

BatchModel::BatchModel(const Model& m) : model(m), skeleton(m.skeleton) {
  const Skeleton& s = skeleton;
  for (int k = 0; k < s.dof_count(); ++k) dof_by_name.emplace(s.dof_name(k), k);
}

Result<BatchProblem> parse_batch_problem(std::string_view line, const BatchModel& m) {
  Result<JsonValue> doc = parse_json(line);
  if (!doc) return make_error(doc.error());
  if (doc->type != JsonValue::Type::kObject)
    return make_error("expected a JSON object, got " + std::string(json_type_name(doc->type)));
  if (auto ok = only_keys(*doc, kKeys, ""); !ok) return make_error(ok.error());
  const Skeleton& s = m.skeleton;
  BatchProblem p;
  Constraints& c = p.constraints;
  if (auto ok = read_pins(doc->find("pins"), m.model, c); !ok) return make_error(ok.error());
  if (auto ok = read_orientations(doc->find("orientations"), m.model, c); !ok)
    return make_error(ok.error());
  if (const JsonValue* com = doc->find("com_xy")) {
    auto xy = numbers(com, "com_xy", 2);
    if (!xy) return make_error(xy.error());
    c.com = {true, (*xy)[0], (*xy)[1]};
  }
  if (c.rows() == 0) return make_error("nothing to solve: give pins, orientations or com_xy");
  if (auto ok = read_held(*doc, m, c); !ok) return make_error(ok.error());
  if (const JsonValue* q0 = doc->find("q0")) {
    auto q = numbers(q0, "q0", 0);
    if (!q) return make_error(q.error());
    if (q->size() != static_cast<std::size_t>(s.dof_count()))
      return make_error("q0: expected " + std::to_string(s.dof_count()) +
                        " numbers (one per DOF), got " + std::to_string(q->size()));
    p.q0 = std::move(q).value();
  }
  return p;
}

}  // namespace marionette::cli
