// Synthetic workcells for the launch benchmarks: the demo workcell plus `n` more tables with spots, poses
// and cups (SkiROS2 conventions), and task files of many skill instances.
#pragma once

#include <sstream>
#include <string>

namespace ezs_bench {

/// A scene of roughly `elements` elements (about 8 per extra table).
inline std::string scene_text(const std::string& demo, int elements) {
  std::ostringstream s;
  s << demo;
  for (int i = 0, id = 1000; i < elements / 8; ++i, id += 8) {
    const std::string t = "skiros:Workstation-" + std::to_string(id),
                      spot = "skiros:TableSpot-" + std::to_string(id + 1),
                      spot2 = "skiros:TableSpot-" + std::to_string(id + 2),
                      cup = "skiros:Product-" + std::to_string(id + 3),
                      grasp = "skiros:GraspingPose-" + std::to_string(id + 4),
                      above = "skiros:ApproachPose-" + std::to_string(id + 5),
                      place = "skiros:PlacingPose-" + std::to_string(id + 6),
                      above2 = "skiros:ApproachPose-" + std::to_string(id + 7);
    s << "skiros:Scene-0 skiros:contain " << t << " .\n"
      << t << " a skiros:Workstation ; skiros:contain " << spot << ", " << spot2 << " .\n"
      << spot << " a skiros:TableSpot ; skiros:Reachable true ; skiros:contain " << cup << " .\n"
      << spot2 << " a skiros:TableSpot ; skiros:hasA " << place << ", " << above2 << " .\n"
      << cup << " a skiros:Product ; skiros:Weight \"0.2\"^^xsd:float ; skiros:hasA " << grasp << ", " << above
      << " .\n"
      << grasp << " a skiros:GraspingPose ; skiros:PositionZ \"0.07\"^^xsd:float .\n"
      << above << " a skiros:ApproachPose ; skiros:PositionZ \"0.25\"^^xsd:float .\n"
      << place << " a skiros:PlacingPose .\n"
      << above2 << " a skiros:ApproachPose .\n";
  }
  return s.str();
}

/// A task of `n` skill instances (pick/place pairs on the demo's cup and spots, in sequences of 10).
/// A task of n stow instances: the library's configured compound skill, traced at launch
/// (docs/launch-checks.md#configured-values).
inline std::string stow_task_text(int n) {
  std::ostringstream t;
  t << "<task name=\"many_stows\">\n<sequence>\n";
  for (int i = 0; i < n; ++i)
    t << "<skill type=\"stow\" Object=\"skiros:Product-9\" Gripper=\"rparts:GripperEffector-5\"/>\n";
  t << "</sequence>\n</task>\n";
  return t.str();
}

inline std::string task_text(int n) {
  std::ostringstream t;
  t << "<task name=\"many\">\n<sequence>\n";
  for (int i = 0; i < n; i += 2) {
    if (i % 10 == 0) t << "<sequence>\n";
    t << "<skill type=\"pick\" Object=\"skiros:Product-9\" Gripper=\"rparts:GripperEffector-5\"/>\n"
      << "<skill type=\"place\" Object=\"skiros:Product-9\" Gripper=\"rparts:GripperEffector-5\" "
         "PlacingLocation=\"skiros:TableSpot-7\"/>\n";
    if (i % 10 == 8 || i + 2 >= n) t << "</sequence>\n";
  }
  t << "</sequence>\n</task>\n";
  return t.str();
}

}  // namespace ezs_bench
