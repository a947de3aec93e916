// The ontology loaded at launch as class records (ClassLattice): what the tree rules' class tests read at launch,
// alone and against the compiled records of the same classes.
#include <doctest/doctest.h>

#include <ezskiros/onto/skiros.hpp>

#include "ezskiros/ontology/ontology_loader.hpp"
#include "ezskiros/runtime/class_lattice.hpp"

namespace {
const std::string sumo_ns = "http://www.inf.ufrgs.br/phi-group/ontologies/sumo.owl#";
const std::string rparts_ns = "http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#";
}  // namespace

TEST_CASE("an element can be of two classes that meet below both, as cora:Robot is a sumo:Agent and a sumo:Device") {
  ezs::ontology::Diagnostics diag;
  const ezs::ontology::OntologyModel onto = ezs::ontology::load_ontology({{EZS_PROJECT_ONTOLOGY}, {}}, diag);
  const ezs::runtime::ClassLattice lattice(onto);
  const ezs::class_node* agent = lattice.find(sumo_ns + "Agent");
  const ezs::class_node* device = lattice.find(sumo_ns + "Device");
  const ezs::class_node* arm = lattice.find(rparts_ns + "ArmDevice");
  REQUIRE(agent != nullptr);
  REQUIRE(device != nullptr);
  REQUIRE(arm != nullptr);
  CHECK_FALSE(ezs::is_subclass(agent, device));
  CHECK_FALSE(ezs::is_subclass(device, agent));
  CHECK(ezs::elements_can_be_both(agent, device));
  CHECK(ezs::elements_can_be_both(device, agent));
  // No class is both an agent and an arm.
  CHECK_FALSE(ezs::elements_can_be_both(agent, arm));
  // The loaded records against the compiled ones (a task parameter against a skill's).
  CHECK(ezs::elements_can_be_both(agent, &ezs::class_node_of<sumo::Device>));
  CHECK(ezs::elements_can_be_both(&ezs::class_node_of<sumo::Agent>, device));
  CHECK_FALSE(ezs::elements_can_be_both(&ezs::class_node_of<sumo::Agent>, arm));
}
