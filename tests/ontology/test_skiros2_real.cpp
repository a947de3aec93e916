// The real SkiROS2 ontology files, as users have them (../shared/skiros2; skipped when absent).
#include <doctest/doctest.h>

#include <algorithm>
#include <set>

#include "../test_support.hpp"
#include "ezskiros/ontology/ontology_loader.hpp"

using namespace ezs::ontology;

namespace {
const std::string SUMO = "http://www.inf.ufrgs.br/phi-group/ontologies/sumo.owl#";
const std::string CORA = "http://www.inf.ufrgs.br/phi-group/ontologies/cora.owl#";
const std::string RPARTS = "http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#";
const std::string SKIROS = "http://rvmi.aau.dk/ontologies/skiros.owl#";

std::vector<std::string> six() {
  return {ezs_test::shared("owl/skiros.owl"),
          ezs_test::shared("owl/skirosExtra.owl"),
          ezs_test::shared("owl/IEEE-1872-2015/RParts.owl"),
          ezs_test::shared("owl/IEEE-1872-2015/cora.owl"),
          ezs_test::shared("owl/IEEE-1872-2015/coraX.owl"),
          ezs_test::shared("owl/IEEE-1872-2015/sumo.owl")};
}
}  // namespace

TEST_CASE("the six SkiROS2 files load in any order into the same model, without warnings") {
  ezs_test::require_shared();
  auto files = six();
  std::sort(files.begin(), files.end());
  std::uint64_t first = 0;
  int orders = 0;
  do {
    Diagnostics diag;
    const OntologyModel m = load_ontology({files, {}}, diag);
    CHECK(diag.warnings().empty());
    if (orders == 0) first = m.fingerprint();
    CHECK(m.fingerprint() == first);
    ++orders;
  } while (std::next_permutation(files.begin(), files.end()) && orders < 24);
}

TEST_CASE("SkiROS2: the hierarchy and the typing the skills rely on") {
  ezs_test::require_shared();
  Diagnostics diag;
  const OntologyModel m = load_ontology({six(), {}}, diag);
  CHECK(m.is_subclass(RPARTS + "GripperEffector", SUMO + "Device"));
  CHECK(m.is_subclass(CORA + "Robot", SUMO + "Agent"));
  CHECK(m.is_subclass(CORA + "Robot", SUMO + "Device"));
  CHECK(m.properties.at(CORA + "robotPart").domain == TypeConstraint{{SUMO + "Device"}});
  CHECK(m.properties.at(CORA + "robotPart").range == TypeConstraint{{CORA + "Robot"}});
  CHECK(m.properties.at(SKIROS + "hasA").domain.empty());
  CHECK(m.curie(SKIROS + "Product") == "skiros:Product");
  CHECK(m.curie(RPARTS + "GripperEffector") == "rparts:GripperEffector");
  CHECK(m.curie("http://www.inf.ufrgs.br/phi-group/ontologies/coraX.owl#PhysicalEnvironment") ==
        "corax:PhysicalEnvironment");
  CHECK(m.expand("skiros:Product") == SKIROS + "Product");
}

TEST_CASE("SkiROS2: the class-level relations its abstract conditions ask about (someValuesFrom restrictions)") {
  ezs_test::require_shared();
  Diagnostics diag;
  const OntologyModel m = load_ontology({six(), {}}, diag);
  // skiros.owl: cora:Robot ⊑ skiros:hasA some sumo:Device; skiros:Container ⊑ sumo:isLocationOf some
  // skiros:Manipulatable; sumo:Agent ⊑ skiros:hasSkill some skiros:Skill.
  CHECK(m.classes.at(CORA + "Robot").class_relations.at(SKIROS + "hasA") == std::set<std::string>{SUMO + "Device"});
  CHECK(m.relates_classes(CORA + "Robot", SKIROS + "hasA", RPARTS + "GripperEffector"));  // a Device
  CHECK(m.relates_classes(SKIROS + "Container", SUMO + "isLocationOf", SKIROS + "Product"));
  CHECK(m.relates_classes(CORA + "Robot", SKIROS + "hasSkill", SKIROS + "Skill"));  // inherited from sumo:Agent
  CHECK_FALSE(m.relates_classes(SKIROS + "Product", SKIROS + "hasSkill", SKIROS + "Skill"));
  CHECK_FALSE(m.relates_classes(CORA + "Robot", SKIROS + "contain", RPARTS + "GripperEffector"));
}

TEST_CASE("SkiROS2: skiros.owl alone resolves its imports on the search path") {
  ezs_test::require_shared();
  Diagnostics diag;
  const OntologyModel m = load_ontology(
      {{ezs_test::shared("owl/skiros.owl")}, {ezs_test::shared("owl"), ezs_test::shared("owl/IEEE-1872-2015")}}, diag);
  CHECK(m.is_subclass(SKIROS + "Product", SUMO + "Object"));
  CHECK(diag.warnings().empty());
}
