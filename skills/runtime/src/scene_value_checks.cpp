// The scene's values against what the simulation and the skill manager can use: finite numbers, positive
// sizes and weights, unit orientations, known shapes, and SkiROS2's scene tree (every element in at most
// one container, no containment cycles). Whatever these refuse never reaches ODE or the planner.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>

#include "ezskiros/ontology/workcell_ranges.hpp"
#include "ezskiros/runtime/frames.hpp"
#include "ezskiros/runtime/launch_checker.hpp"
#include "ezskiros/runtime/literals.hpp"

namespace ezs::runtime {

namespace {

const std::string S = "http://rvmi.aau.dk/ontologies/skiros.owl#";
const std::string R = "http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#";

// What the simulated workcell can hold (docs/troubleshooting.md#size-out-of-range and the sections after it),
// the same ranges as a URDF's.
constexpr double kMinSize = ontology::workcell::min_size, kMaxSize = ontology::workcell::max_size;
constexpr double kMinWeight = ontology::workcell::min_weight, kMaxWeight = ontology::workcell::max_weight;
constexpr double kMaxPosition = ontology::workcell::max_position;

/// A number as the simulation reads it (strtod), or nothing when the value is no number at all (that is
/// literal-datatype's to report).
std::optional<double> number_of(const std::string& lexical) {
  if (lexical.empty()) return std::nullopt;
  char* end = nullptr;
  const double d = std::strtod(lexical.c_str(), &end);
  if (end != lexical.c_str() + lexical.size()) return std::nullopt;
  return d;
}

const DataValue* value_of(const Element& e, const std::string& property) {
  for (const auto& d : e.data)
    if (d.property == property) return &d;
  return nullptr;
}

void check_numbers(const WorldModel& w, const Element& e, const std::string& file, Report& report) {
  const std::string who = w.curie(e.id);
  for (const auto& d : e.data) {
    const bool numeric_property =
        d.property.rfind(S, 0) == 0 &&
        (d.property.find("Position", S.size()) == S.size() || d.property.find("Orientation", S.size()) == S.size() ||
         d.property.find("Size", S.size()) == S.size() || d.property == S + "Weight");
    const auto v = number_of(d.value.lexical);
    if (!v) continue;
    if (!std::isfinite(*v) && (numeric_property || d.value.datatype.find("XMLSchema#") != std::string::npos))
      report.error("non-finite-number", file, d.line,
                   who + " " + w.curie(d.property) + " \"" + d.value.lexical +
                       "\" is not a finite number (NaN, infinite or out of range)");
  }
  // Positive, and within what a rigid-body simulation of a workcell can hold: ODE aborts on bodies of 1e-300 kg
  // or 1e300 m (its normalisation asserts), so the ranges below are refused before it sees them.
  for (const char* axis : {"SizeX", "SizeY", "SizeZ"})
    if (const DataValue* d = value_of(e, S + axis))
      if (const auto v = number_of(d->value.lexical); v && std::isfinite(*v)) {
        if (*v <= 0)
          report.error("non-positive-size", file, d->line,
                       who + " skiros:" + axis + " is " + number_text(*v) + ": sizes are positive (metres)");
        else if (*v < kMinSize || *v > kMaxSize)
          report.error("size-out-of-range", file, d->line,
                       who + " skiros:" + axis + " is " + number_text(*v) + " m: sizes are from " +
                           number_text(kMinSize) + " to " + number_text(kMaxSize) + " m");
      }
  if (const DataValue* d = value_of(e, S + "Weight"))
    if (const auto v = number_of(d->value.lexical); v && std::isfinite(*v)) {
      if (*v <= 0)
        report.error("non-positive-weight", file, d->line,
                     who + " skiros:Weight is " + number_text(*v) + ": a weight is positive (kilograms)");
      else if (*v < kMinWeight || *v > kMaxWeight)
        report.error("weight-out-of-range", file, d->line,
                     who + " skiros:Weight is " + number_text(*v) + " kg: weights are from " + number_text(kMinWeight) +
                         " to " + number_text(kMaxWeight) + " kg");
    }
  for (const char* axis : {"PositionX", "PositionY", "PositionZ"})
    if (const DataValue* d = value_of(e, S + axis))
      if (const auto v = number_of(d->value.lexical); v && std::isfinite(*v) && std::abs(*v) > kMaxPosition)
        report.error("position-out-of-range", file, d->line,
                     who + " skiros:" + axis + " is " + number_text(*v) + " m: positions are within " +
                         number_text(kMaxPosition) + " m of the origin");
}

void check_orientation(const WorldModel& w, const Element& e, const std::string& file, Report& report) {
  const DataValue* q[4] = {value_of(e, S + "OrientationX"), value_of(e, S + "OrientationY"),
                           value_of(e, S + "OrientationZ"), value_of(e, S + "OrientationW")};
  if (q[3] == nullptr) return;  // no orientation: the default one
  double norm2 = 0;
  for (const DataValue* c : q) {
    const auto v = c == nullptr ? std::optional<double>(0.0) : number_of(c->value.lexical);
    if (!v || !std::isfinite(*v)) return;  // reported as a number
    norm2 += *v * *v;
  }
  const double norm = std::sqrt(norm2);
  if (norm < 1e-6)
    report.error("orientation-not-unit", file, q[3]->line,
                 w.curie(e.id) + " has the orientation quaternion (0, 0, 0, 0), which is no rotation");
  else if (std::abs(norm - 1) > 1e-3)
    report.warning("orientation-not-unit", file, q[3]->line,
                   w.curie(e.id) + " has an orientation quaternion of norm " + number_text(norm) +
                       "; it is normalised (write a unit quaternion to silence this)");
}

void check_shape(const WorldModel& w, const Element& e, const std::string& file, Report& report) {
  const DataValue* d = value_of(e, S + "Shape");
  if (d == nullptr) return;
  static const std::set<std::string> known = {"box", "cylinder", "sphere"};
  if (!known.count(d->value.lexical))
    report.error("unknown-shape", file, d->line,
                 w.curie(e.id) + " skiros:Shape \"" + d->value.lexical +
                     "\" is no shape the simulation has (box, cylinder or sphere)");
}

/// SkiROS2's scene is a tree over skiros:contain: one container per element, and no element inside itself.
void check_containment(const WorldModel& w, const std::string& file, Report& report) {
  const std::string contain = S + "contain";
  std::map<std::string, std::vector<const Relation*>> containers;  // element -> the relations containing it
  for (const auto& [id, e] : w.elements())
    for (const Relation* r : w.relations_of(id))
      if (r->property == contain) containers[r->object].push_back(r);
  for (const auto& [id, by] : containers)
    if (by.size() > 1)
      report.error("two-containers", file, by[1]->line,
                   w.curie(id) + " is contained by " + w.curie(by[0]->subject) + " and by " + w.curie(by[1]->subject) +
                       ": an element is in one place (SkiROS2's scene tree)");
  // A cycle: walk up from every element; reported once, at the relation that closes it. A walk that reaches
  // the top settles every element on its way: walks that meet one stop there (linear in the scene, not in
  // the scene times its depth).
  std::set<std::string> reported;
  std::set<std::string> settled;
  for (const auto& [start, by] : containers) {
    if (settled.count(start)) continue;
    std::vector<std::string> path{start};
    std::set<std::string> seen{start};
    bool ends = true;
    for (std::string at = start; containers.count(at);) {
      const Relation* up = containers.at(at).front();
      at = up->subject;
      if (settled.count(at)) break;
      if (seen.count(at)) {
        ends = false;
        if (at != start || reported.count(start)) break;
        std::string chain;
        for (const auto& p : path) chain += w.curie(p) + " in ";
        for (const auto& p : path) reported.insert(p);
        report.error("containment-cycle", file, up->line,
                     w.curie(start) + " is inside itself: " + chain + w.curie(start));
        break;
      }
      seen.insert(at);
      path.push_back(at);
    }
    if (ends) settled.insert(path.begin(), path.end());
  }
}

/// SkiROS2's frame tree: every BaseFrameId names an element (or the world), and no chain of them comes back to
/// where it started (reported once, at the BaseFrameId that closes it).
void check_frames(const WorldModel& w, const std::string& file, Report& report) {
  const FrameIndex frames(w);
  std::map<std::string, BaseFrame> parent;  // element -> its base frame, where it names an element
  for (const auto& [id, e] : w.elements()) {
    BaseFrame f = frames.base_frame(e);
    if (f.kind == BaseFrame::Kind::unknown)
      report.error("unknown-frame", file, f.line ? f.line : e.line,
                   w.curie(id) + "'s skiros:BaseFrameId \"" + f.name +
                       "\" names no element (no skiros:FrameId, CURIE or IRI is that; \"\", \"world\" and \"map\" "
                       "are the world frame)");
    else if (f.kind == BaseFrame::Kind::element)
      parent.emplace(id, std::move(f));
  }
  std::set<std::string> settled;  // elements whose chain reaches the world
  for (const auto& [start, first] : parent) {
    std::vector<std::string> path{start};
    std::set<std::string> seen{start};
    bool cycle = false, loops = false;  // back to start; into a cycle elsewhere (its members report it)
    for (std::string at = start; parent.count(at) && !settled.count(at);) {
      at = parent.at(at).element;
      if (seen.count(at)) {
        cycle = at == start;
        loops = !cycle;
        break;
      }
      seen.insert(at);
      path.push_back(at);
    }
    if (!cycle) {
      if (!loops) settled.insert(path.begin(), path.end());
      continue;
    }
    // Reported from the chain's smallest id only, so a cycle of n frames is one error.
    if (*std::min_element(path.begin(), path.end()) != start) continue;
    std::string chain;
    for (const auto& p : path) chain += w.curie(p) + " in ";
    const BaseFrame& closing = parent.at(path.back());
    report.error("frame-cycle", file, closing.line,
                 "frames form a cycle: " + chain + w.curie(start) +
                     " (each pose is given in the frame its skiros:BaseFrameId names)");
  }
}

}  // namespace

void check_scene_values(const WorldModel& w, const std::string& file, Report& report) {
  for (const auto& [id, e] : w.elements()) {
    check_numbers(w, e, file, report);
    check_orientation(w, e, file, report);
    check_shape(w, e, file, report);
  }
  check_containment(w, file, report);
  check_frames(w, file, report);
}

void check_runnable(const WorldModel& w, const std::string& file, Report& report) {
  if (w.of_class(R + "ArmDevice").empty())
    report.error("no-arm", file, 0, "the scene has no rparts:ArmDevice: there is no arm to run the task with");
}

}  // namespace ezs::runtime
