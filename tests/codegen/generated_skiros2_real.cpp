// The real SkiROS2 ontology set, generated: the hierarchy and traits the issue names.
#include <ezskiros/onto/skiros2_real.hpp>

static_assert(std::derived_from<rparts::GripperEffector, sumo::Device>);
static_assert(std::derived_from<cora::Robot, sumo::Agent>);
static_assert(std::derived_from<cora::Robot, sumo::Device>);
static_assert(std::derived_from<cora::Robot, sumo::Entity>);  // reached through both parents: one base
static_assert(std::is_same_v<ezs::domain_t<cora::robotPart>, sumo::Device>);
static_assert(std::is_same_v<ezs::range_t<cora::robotPart>, cora::Robot>);
static_assert(std::is_same_v<ezs::super_t<cora::robotPart>, ezs::type_list<sumo::part>>);
static_assert(std::is_same_v<ezs::inverse_t<sumo::hasPart>, sumo::part>);
// skiros:hasA has no domain or range in the real files: it constrains nothing.
static_assert(std::is_same_v<ezs::domain_t<skiros::hasA>, ezs::thing>);
static_assert(std::is_same_v<ezs::range_t<skiros::PositionX>, ezs::xsd::float_>);
static_assert(ezs::curie_v<skiros::Product> == "skiros:Product");
static_assert(ezs::iri_v<rparts::GripperEffector> ==
              "http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#GripperEffector");
static_assert(ezs::iri_v<cora::robotPart> == "http://www.inf.ufrgs.br/phi-group/ontologies/cora.owl#robotPart");
static_assert(ezs::names_of<skiros::hasA>.iri == "http://rvmi.aau.dk/ontologies/skiros.owl#hasA");
static_assert(ezs::iri_v<ezs::thing> == "http://www.w3.org/2002/07/owl#Thing");
// Properties are no classes.
static_assert(ezs::ontology_class<skiros::Product> && !ezs::ontology_class<skiros::hasA> &&
              !ezs::ontology_class<skiros::PositionX>);
// skirosExtra.owl adds a second parent to skiros:Product, merged into the same class.
static_assert(std::derived_from<skiros::Product, skiros::Manipulatable>);
static_assert(std::derived_from<skiros::Starter, skiros::Product>);
// skiros:Scene owl:equivalentClass coraX:PhysicalEnvironment: one type under both names.
static_assert(std::is_same_v<corax::PhysicalEnvironment, skiros::Scene>);
static_assert(std::derived_from<cora::RoboticEnvironment, skiros::Scene>);
// skiros:operator is a C++ keyword.
static_assert(ezs::curie_v<skiros::operator_> == "skiros:operator");
static_assert(!std::derived_from<skiros::Product, sumo::Device>);

int main() {
  return 0;
}
