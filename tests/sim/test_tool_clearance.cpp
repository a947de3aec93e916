// sim::ToolClearance: the links the arm's last joint carries, placed with the tool centre point at a pose, against
// the scene's objects. The demo arm's gripper (sim/data/ezs_ur5.urdf): a palm 4 cm deep at the flange, two fingers
// 1 cm thick whose inner faces are 1 cm apart closed and 9 cm apart open (4 cm each), their tips 1 cm past the tcp.
#include <doctest/doctest.h>

#include "ezskiros/sim/tool_clearance.hpp"
#include "workcell.hpp"

using ezs::planner::ArmModel;
using ezs::planner::kFingerOpen;
using ezs::sim::SceneSpec;
using ezs::sim::ToolClearance;
using ezs_test::box;
using ezs_test::down_at;

namespace {
const auto everything = [](std::size_t) { return true; };
}  // namespace

TEST_CASE("the tool at a pose: an object between the open fingers touches them only closed") {
  const ArmModel arm = ArmModel::from_urdf(EZS_ARM_URDF);
  SceneSpec scene;
  scene.objects.push_back({"block", box(0.04, 0.04, 0.04, {0.5, 0, 0.5}), 0.2, "skiros:Product-1"});
  const ToolClearance tool(arm, scene);
  CHECK(tool.touches(down_at(0.5, 0, 0.5), kFingerOpen, everything).empty());
  CHECK(tool.touches(down_at(0.5, 0, 0.5), 0, everything) == "finger_left touches skiros:Product-1");
  // 10 cm higher, the fingertips end 1 cm above it, open or closed.
  CHECK(tool.touches(down_at(0.5, 0, 0.61), 0, everything).empty());
}

TEST_CASE("the tool at a pose: an object wider than the fingers open touches them open, and the palm lower down") {
  const ArmModel arm = ArmModel::from_urdf(EZS_ARM_URDF);
  SceneSpec scene;
  scene.objects.push_back({"plank", box(0.2, 0.02, 0.04, {0.5, 0, 0.5}), 0, ""});  // no label: its id
  const ToolClearance tool(arm, scene);
  CHECK(tool.touches(down_at(0.5, 0, 0.5), kFingerOpen, everything) == "finger_left touches plank");
  // The tcp 5 cm lower: the palm (4 cm deep, 4 cm above the fingertips' root) reaches down into it.
  CHECK(tool.touches(down_at(0.5, 0, 0.45), kFingerOpen, everything) == "tool0 touches plank");
  // The tool turned a quarter about its axis: the fingers close along y, across the plank's 2 cm.
  Eigen::Isometry3d turned = down_at(0.5, 0, 0.5);
  turned.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  CHECK(tool.touches(turned, kFingerOpen, everything).empty());
  CHECK(tool.touches(turned, 0, everything) == "finger_left touches plank");
}

TEST_CASE("the tool at a pose: only the objects asked about, the lowest index first") {
  const ArmModel arm = ArmModel::from_urdf(EZS_ARM_URDF);
  SceneSpec scene;
  scene.objects.push_back({"far", box(0.1, 0.1, 0.1, {0, 2, 0}), 0, ""});
  scene.objects.push_back({"wall", box(0.3, 0.3, 0.3, {0.5, 0, 0.5}), 0, ""});
  scene.objects.push_back({"cup", box(0.3, 0.3, 0.3, {0.5, 0, 0.5}), 0.2, ""});
  const ToolClearance tool(arm, scene);
  CHECK(tool.touches(down_at(0.5, 0, 0.5), kFingerOpen, everything) == "wrist_3_link touches wall");
  CHECK(tool.touches(down_at(0.5, 0, 0.5), kFingerOpen, [](std::size_t o) { return o == 2; }) ==
        "wrist_3_link touches cup");
  CHECK(tool.touches(down_at(0.5, 0, 0.5), kFingerOpen, [](std::size_t o) { return o == 0; }).empty());
}
