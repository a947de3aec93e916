// Which pairs of the arm's own links the collision checker skips: adjacent ones always, and what the robot's SRDF
// says (srdf.hpp).
#include <algorithm>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/planner/arm_model.hpp"
#include "ezskiros/planner/srdf.hpp"

namespace ezs::planner {

namespace {
std::pair<int, int> ordered(int a, int b) {
  return {std::min(a, b), std::max(a, b)};
}
}  // namespace

bool ArmModel::adjacent(int a, int b) const {
  if (a == b) return true;
  const Link& la = links_[static_cast<std::size_t>(a)];
  const Link& lb = links_[static_cast<std::size_t>(b)];
  if (la.parent == b || lb.parent == a) return true;
  if (la.parent >= 0 && la.parent == lb.parent) return true;  // siblings (the two fingers)
  // Links joined by a fixed joint are one body: their neighbours are neighbours too.
  auto fixed_parent = [&](const Link& l) { return l.arm_joint < 0 && l.finger < 0 ? l.parent : -1; };
  if (fixed_parent(la) >= 0 && adjacent(fixed_parent(la), b)) return true;
  if (fixed_parent(lb) >= 0 && adjacent(a, fixed_parent(lb))) return true;
  return false;
}

void ArmModel::ignore_collisions(const Srdf& srdf) {
  if (!srdf.robot.empty() && !robot_name_.empty() && srdf.robot != robot_name_)
    warnings_.push_back(srdf.path + ":" + std::to_string(srdf.robot_line) + ": the SRDF is for robot '" + srdf.robot +
                        "', and " + source_ + " is robot '" + robot_name_ + "'");
  const auto index = [&](const std::string& name, int line) {
    for (std::size_t i = 0; i < links_.size(); ++i)
      if (links_[i].name == name) return static_cast<int>(i);
    throw ontology::InputError({srdf.path, line}, "no link '" + name + "' in " + source_ +
                                                      " (an SRDF's collision rules name the URDF's links)");
  };
  using Kind = SrdfCollisionRule::Kind;
  for (const SrdfCollisionRule& r : srdf.rules) {
    const int a = index(r.link1, r.line);
    if (r.kind == Kind::disable_default) {
      if (default_ignored_.size() < links_.size()) default_ignored_.resize(links_.size(), false);
      default_ignored_[static_cast<std::size_t>(a)] = true;
      continue;
    }
    // A later rule for the same pair replaces an earlier one, as in MoveIt's allowed collision matrix.
    pair_ignored_[ordered(a, index(r.link2, r.line))] = r.kind == Kind::disable;
  }
}

bool ArmModel::self_collision_ignored(int a, int b) const {
  if (adjacent(a, b)) return true;
  if (const auto it = pair_ignored_.find(ordered(a, b)); it != pair_ignored_.end()) return it->second;
  const auto by_default = [&](int l) {
    return static_cast<std::size_t>(l) < default_ignored_.size() && default_ignored_[static_cast<std::size_t>(l)];
  };
  return by_default(a) || by_default(b);
}

}  // namespace ezs::planner
