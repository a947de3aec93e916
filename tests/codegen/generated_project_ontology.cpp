// The project's own ontology, generated: typing axioms present, as the skill library relies on.
#include <ezskiros/onto/skiros.hpp>

static_assert(std::derived_from<rparts::GripperEffector, sumo::Device>);
static_assert(std::derived_from<cora::Robot, sumo::Agent> && std::derived_from<cora::Robot, sumo::Device>);
static_assert(std::is_same_v<ezs::range_t<skiros::hasA>, ezs::union_of<::skiros::TransformationPose, ::sumo::Device>>);
// owl:allValuesFrom: a manipulatable thing (and every subclass) hasA only poses; a robot is not restricted.
static_assert(std::is_same_v<ezs::value_restriction_t<skiros::hasA, skiros::Product>, skiros::TransformationPose>);
static_assert(std::is_same_v<ezs::value_restriction_t<skiros::hasA, cora::Robot>, ezs::thing>);
static_assert(std::is_same_v<ezs::domain_t<skiros::at>, sumo::Object>);
static_assert(ezs::functional_v<skiros::at>);
static_assert(!ezs::functional_v<skiros::contain>);
static_assert(std::is_same_v<ezs::range_t<skiros::ContainerState>, ezs::xsd::string>);
static_assert(
    std::is_same_v<ezs::domain_t<skiros::ContainerState>, ezs::union_of<::rparts::EndEffector, ::skiros::Container>>);
static_assert(ezs::subclass_of<rparts::GripperEffector, ezs::domain_t<skiros::contain>>);
static_assert(ezs::subclass_of<skiros::Product, ezs::range_t<skiros::contain>>);
static_assert(ezs::subclass_of<rparts::GripperEffector, ezs::range_t<skiros::hasA>>);  // a robot hasA its gripper
static_assert(!ezs::subclass_of<skiros::TableSpot, ezs::range_t<skiros::hasA>>);
static_assert(ezs::subclass_of<skiros::GraspingPose, ezs::range_t<skiros::hasA>>);
static_assert(ezs::ObjectProperty<skiros::hasA> && ezs::DataProperty<skiros::PositionX>);
static_assert(ezs_gen_skiros::set::fingerprint != 0);

int main() {
  return 0;
}
