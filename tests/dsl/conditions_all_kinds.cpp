// Every kind of condition SkiROS2 has, in one clean skill, checked at compile time.
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Inspect : ezs::Skill<Inspect> {
  static constexpr std::string_view name = "inspect";
  EZS_INFERRED(cora::Robot, Robot);
  EZS_INFERRED(skiros::Location, ObjectLocation);
  EZS_REQUIRED(skiros::Manipulatable, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_OPTIONAL(skiros::ApproachPose, ApproachPose);

  constexpr void description() {
    pre += ObjectLocation.contain(Object);                                     // relation, member form
    pre += skiros::at(Robot, ObjectLocation);                                  // relation, free call
    pre += ~Gripper.contain(Object);                                           // negation
    pre += Gripper.ContainerState() == "Empty";                                // data: xsd:string
    pre += Object.Weight() <= 2.5;                                             // data: xsd:float
    pre += ObjectLocation.Reachable() == true;                                 // data: xsd:boolean
    pre += ezs::has_property<skiros::PositionX>(Object);                       // has-property
    pre += ezs::on_type<skiros::Product>(Object);                              // on-type
    pre += ezs::is_specified(ApproachPose) || ObjectLocation.contain(Object);  // or
    hold += Robot.at(ObjectLocation);
    post += Gripper.ContainerState() != "Empty";
  }
};
EZS_SKILL_CHECK(Inspect);

int main() {
  return 0;
}
