// A fixed point of the compile-time benchmark: pick and place written against the real SkiROS2 ontology set
// (../shared/skiros2/owl, generated as <ezskiros/onto/skiros2_real.hpp>), as a user with only those files
// would. The real files type few relations (skiros:contain, hasA: no domain or range), so the checks here are
// mostly the class hierarchy's; what they cost is what this measures.
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros2_real.hpp>

struct RealPick : ezs::Skill<RealPick> {
  static constexpr std::string_view name = "real_pick";
  EZS_INFERRED(cora::Robot, Robot);
  EZS_INFERRED(skiros::Location, ObjectLocation);
  EZS_INFERRED(skiros::GraspingPose, GraspPose);
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);

  constexpr void description() {
    pre += Gripper.robotPart(Robot);
    pre += ObjectLocation.contain(Object);
    pre += Object.hasA(GraspPose);
    hold += Gripper.robotPart(Robot);
    post += Gripper.contain(Object);
    post += ~ObjectLocation.contain(Object);
  }
};
EZS_SKILL_CHECK(RealPick);

struct RealPlace : ezs::Skill<RealPlace> {
  static constexpr std::string_view name = "real_place";
  EZS_INFERRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, PlacingLocation);
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);

  constexpr void description() {
    pre += Gripper.robotPart(Robot);
    pre += Gripper.contain(Object);
    hold += Gripper.contain(Object);
    post += PlacingLocation.contain(Object);
    post += ~Gripper.contain(Object);
  }
};
EZS_SKILL_CHECK(RealPlace);

#ifdef EZS_BENCH_REGISTERED  // the records a launcher's registry takes (bench/compile/registered.sh)
constexpr const ezs::skill_info* registered[] = {&ezs::skill_info_v<RealPick>, &ezs::skill_info_v<RealPlace>};
#endif

int main() {
  return 0;
}
