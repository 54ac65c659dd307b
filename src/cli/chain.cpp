#include "chain.hpp"

#include "marionette/formats/text.hpp"

namespace marionette::cli {
namespace {

// The DOF on the path from link `from` (excluded) down to `to`, or -1 if `from` is not above it.
int dof_between(const Skeleton& s, int from, int to) {
  int dof = 0;
  for (int j = to; j != from; j = s.parent(j)) {
    if (j < 0) return -1;
    dof += s.dof_count(j);
  }
  return dof;
}

Result<int> link_arg(const Skeleton& s, const std::string& option, const std::string& name) {
  const int link = s.find_link(name);
  if (link >= 0) return link;
  std::string names;
  for (int i = 0; i < s.link_count() && i < 12; ++i) names += (i ? ", " : "") + s.link(i).name;
  if (s.link_count() > 12) names += ", ...";
  return make_error("--" + option + ": unknown link " + marionette::quoted(name) +
                    " (links: " + names + ")");
}

}  // namespace

int deepest_tip(const Skeleton& s) {
  int best = -1, most = 0;
  for (int i = 0; i < s.link_count(); ++i) {
    if (!s.children(i).empty()) continue;
    const int dof = dof_between(s, -1, i);
    if (dof > most) best = i, most = dof;
  }
  return best;
}

Result<Chain> chain_from_args(const Skeleton& s, const std::optional<std::string>& base,
                              const std::optional<std::string>& tip, int default_tip) {
  Chain c;
  if (base) {
    Result<int> b = link_arg(s, "base", *base);
    if (!b) return make_error(b.error());
    c.base = *b;
  }
  if (tip) {
    Result<int> t = link_arg(s, "tip", *tip);
    if (!t) return make_error(t.error());
    c.tip = *t;
  } else {
    c.tip = default_tip;
  }
  if (c.tip < 0) return make_error("no DOF moves any link of the model: there is nothing to solve");
  const std::string base_name = marionette::quoted(s.link(c.base).name);
  const std::string tip_name = marionette::quoted(s.link(c.tip).name);
  // from the base link (its own joint excluded, as TRAC-IK's chain_start) down to the tip
  c.dof = dof_between(s, base ? c.base : -1, c.tip);
  if (c.dof < 0)
    return make_error("--base " + base_name + " is not above --tip " + tip_name +
                      " (the chain runs from the base link down to the tip link)");
  if (c.dof == 0)
    return make_error("--tip " + tip_name + ": no DOF moves it (every joint from " +
                      (base ? "--base " + base_name : std::string("the root")) +
                      " down to it is fixed)");
  if (c.dof == s.dof_count()) return c;
  // every DOF outside the chain held
  c.held.assign(static_cast<std::size_t>(s.dof_count()), 1);
  for (int j = c.tip; j != (base ? c.base : -1); j = s.parent(j))
    for (int d = 0; d < s.dof_count(j); ++d)
      c.held[static_cast<std::size_t>(s.dof_offset(j) + d)] = 0;
  return c;
}

}  // namespace marionette::cli
