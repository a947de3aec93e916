#include "ezskiros/runtime/launch_checker.hpp"

#include <ezskiros/dsl/child_checks.hpp>

#include "ezskiros/runtime/description_warnings.hpp"
#include "ezskiros/runtime/sequence_restarts.hpp"

namespace ezs::runtime {

std::string closest_name(const std::string& name, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = ~std::size_t{0};
  for (const auto& c : candidates) {
    const std::size_t d = detail::edit_distance(name, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  // Too far off to be a typo: say nothing rather than something misleading.
  return best_distance <= std::max<std::size_t>(2, name.size() / 3) ? best : std::string();
}

CheckedLaunch check_launch_trees(const LaunchInputs& in) {
  CheckedLaunch out;
  Report& report = out.report;
  check_drift(in, report);
  if (in.scene != nullptr) {
    check_scene(*in.scene, in.scene_file, report);
    check_scene_values(*in.scene, in.scene_file, report);
    if (in.task != nullptr) check_runnable(*in.scene, in.scene_file, report);
  }
  if (in.skills != nullptr) {
    out.trees = build_launch_trees(in.task, *in.skills, in.config, report);
    check_description_warnings(*in.skills, out.trees, report);
    check_sequence_restarts(*in.skills, out.trees, report);
  }
  check_configured_trees(in, out.trees, report);
  check_start_trees(out.trees, report);
  if (in.task != nullptr) check_task(in, out.trees, report, &out.started);
  check_implementations(in, out.trees, report);
  return out;
}

Report check_launch(const LaunchInputs& in) {
  return check_launch_trees(in).report;
}

}  // namespace ezs::runtime
