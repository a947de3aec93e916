#include "ezskiros/ontology/ontology_builder.hpp"

#include <doctest/doctest.h>

#include "../test_support.hpp"
#include "ezskiros/ontology/rdf_xml_reader.hpp"
#include "ezskiros/ontology/turtle_reader.hpp"

using namespace ezs::ontology;

namespace {
const std::string B = "http://example.org/base.owl#";
OntologyModel base_model(Diagnostics& diag) {
  return build_model({read_rdf_xml(ezs_test::data("base.owl"))}, diag);
}
}  // namespace

TEST_CASE("classes, several parents, and subsumption") {
  Diagnostics diag;
  const OntologyModel m = base_model(diag);
  CHECK(diag.warnings().empty());
  REQUIRE(m.classes.count(B + "MultiTool"));
  CHECK(m.classes.at(B + "MultiTool").parents == std::set<std::string>{B + "Gadget", B + "Tool"});
  CHECK(m.is_subclass(B + "MultiTool", B + "Thing1"));
  CHECK(m.is_subclass(B + "MultiTool", B + "MultiTool"));
  CHECK_FALSE(m.is_subclass(B + "Thing1", B + "Tool"));
  CHECK(m.classes.at(B + "Gadget").comment == "A small device.");
}

TEST_CASE("restrictions, intersections and complements are skipped, not failed") {
  Diagnostics diag;
  const OntologyModel m = base_model(diag);
  CHECK(m.classes.at(B + "MultiTool").parents.size() == 2);  // the someValuesFrom restriction is not a parent
  CHECK(m.classes.at(B + "Weird").equivalent.empty());
}

TEST_CASE("owl:equivalentClass to a named class: one group, subsumption both ways") {
  Diagnostics diag;
  const OntologyModel m = base_model(diag);
  CHECK(m.canonical(B + "Spot") == B + "Position");
  CHECK(m.is_subclass(B + "Position", B + "Place"));
  CHECK(m.is_subclass(B + "Spot", B + "Position"));
  CHECK(m.is_subclass(B + "Position", B + "Spot"));
}

TEST_CASE("owl:disjointWith is symmetric and inherited") {
  Diagnostics diag;
  const OntologyModel m = base_model(diag);
  CHECK(m.disjoint(B + "Tool", B + "Place"));
  CHECK(m.disjoint(B + "Place", B + "MultiTool"));
  CHECK(m.disjoint(B + "Spot", B + "Tool"));
  CHECK_FALSE(m.disjoint(B + "Gadget", B + "Place"));
}

TEST_CASE("object and data properties: union domains, ranges, inverse, super, functional") {
  Diagnostics diag;
  const OntologyModel m = base_model(diag);
  const PropertyInfo& holds = m.properties.at(B + "holds");
  CHECK(holds.kind == PropertyKind::object);
  CHECK(holds.domain == TypeConstraint{{B + "Gadget", B + "Place"}});
  CHECK(holds.range == TypeConstraint{{B + "Tool"}});
  CHECK(holds.inverse == std::set<std::string>{B + "heldBy"});
  CHECK(m.properties.at(B + "heldBy").inverse == std::set<std::string>{B + "holds"});
  const PropertyInfo& grips = m.properties.at(B + "grips");
  CHECK(grips.functional);
  CHECK(grips.supers == std::set<std::string>{B + "holds"});
  CHECK(m.is_subproperty(B + "grips", B + "holds"));
  const PropertyInfo& weight = m.properties.at(B + "weight");
  CHECK(weight.kind == PropertyKind::data);
  CHECK(weight.range == TypeConstraint{{"http://www.w3.org/2001/XMLSchema#float"}});
  CHECK(m.properties.at(B + "relates").domain.empty());  // no domain: no constraint
}

TEST_CASE("individuals with their classes") {
  Diagnostics diag;
  const OntologyModel m = base_model(diag);
  REQUIRE(m.individuals.count(B + "hammer"));
  CHECK(m.individuals.at(B + "hammer").types == std::set<std::string>{B + "Tool"});
}

TEST_CASE("a file that only adds typing to properties declared elsewhere is merged") {
  Diagnostics diag;
  const OntologyModel m =
      build_model({read_rdf_xml(ezs_test::data("base.owl")), read_turtle(ezs_test::data("typing_extra.ttl"))}, diag);
  CHECK(diag.warnings().empty());
  const PropertyInfo& relates = m.properties.at(B + "relates");
  CHECK(relates.kind == PropertyKind::object);
  CHECK(relates.domain == TypeConstraint{{B + "Tool"}});
  CHECK(relates.range == TypeConstraint{{B + "Place"}});
  CHECK(m.properties.at(B + "label2").range == TypeConstraint{{"http://www.w3.org/2001/XMLSchema#string"}});
}

TEST_CASE("prefixes are the namespace's last segment, lower-cased, as SkiROS2 derives them") {
  Diagnostics diag;
  const OntologyModel m = base_model(diag);
  CHECK(m.curie(B + "Tool") == "base:Tool");
  CHECK(m.expand("base:Tool") == B + "Tool");
  CHECK_FALSE(m.expand("nope:Tool").has_value());
}

TEST_CASE("a cycle in rdfs:subClassOf is an error naming the cycle and the line") {
  Diagnostics diag;
  try {
    (void)build_model({read_turtle(ezs_test::data("cycle.ttl"))}, diag);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          ezs_test::data("cycle.ttl") + ":7: error: cycle in rdfs:subClassOf: cycle:A ⊑ cycle:B ⊑ cycle:C ⊑ cycle:A");
  }
}

TEST_CASE("a domain naming an undeclared class is a warning, and the class is modelled") {
  Diagnostics diag;
  const OntologyModel m = build_model({read_turtle(ezs_test::data("undeclared_domain.ttl"))}, diag);
  REQUIRE(diag.warnings().size() == 1);
  CHECK(diag.warnings()[0] == ezs_test::data("undeclared_domain.ttl") +
                                  ":6: warning: <http://example.org/undeclared.owl#Ghost> is the domain of "
                                  "undeclared:p but no file declares it as a class; treating it as a class");
  CHECK(m.classes.count("http://example.org/undeclared.owl#Ghost") == 1);
}

TEST_CASE("the fingerprint changes with what the types depend on, not with file order") {
  Diagnostics diag;
  const auto a =
      build_model({read_rdf_xml(ezs_test::data("base.owl")), read_turtle(ezs_test::data("typing_extra.ttl"))}, diag);
  const auto b =
      build_model({read_turtle(ezs_test::data("typing_extra.ttl")), read_rdf_xml(ezs_test::data("base.owl"))}, diag);
  const auto c = build_model({read_rdf_xml(ezs_test::data("base.owl"))}, diag);
  CHECK(a.fingerprint() == b.fingerprint());
  CHECK(a.fingerprint() != c.fingerprint());
}

TEST_CASE("owl:class (lower case), as SkiROS2 writes skill classes into the scenes it saves, declares a class") {
  Diagnostics diag;
  const OntologyModel m = build_model({read_turtle_text("@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
                                                        "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
                                                        "@prefix e: <http://e/#> .\n"
                                                        "e:Pick a owl:class ; rdfs:subClassOf e:Skill .\n"
                                                        "e:Skill a owl:Class .\n",
                                                        "scene.ttl")},
                                      diag);
  REQUIRE(m.classes.count("http://e/#Pick") == 1);
  CHECK(m.classes.at("http://e/#Pick").declared);
  CHECK(m.is_subclass("http://e/#Pick", "http://e/#Skill"));
  // Once per file, at the first one, naming the fix.
  REQUIRE(diag.warnings().size() == 1);
  CHECK(diag.warnings()[0] ==
        "scene.ttl:4: warning: 'owl:class' (lower case) is not OWL; read as owl:Class here and in the rest of this "
        "file (SkiROS2 writes it when it saves a scene); write owl:Class");
}
