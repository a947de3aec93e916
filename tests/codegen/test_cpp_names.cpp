#include "ezskiros/codegen/cpp_names.hpp"

#include <doctest/doctest.h>

#include <algorithm>

#include "../test_support.hpp"
#include "ezskiros/ontology/ontology_builder.hpp"
#include "ezskiros/ontology/turtle_reader.hpp"

using namespace ezs::codegen;
using namespace ezs::ontology;

namespace {
const std::string N = "http://example.org/naming.owl#";
}

TEST_CASE("identifiers: keywords, hyphens, leading digits and reserved spellings") {
  CHECK(cpp_identifier("operator") == "operator_");
  CHECK(cpp_identifier("class") == "class_");
  CHECK(cpp_identifier("Gripper-Finger") == "Gripper_Finger");
  CHECK(cpp_identifier("2nd") == "_2nd");
  CHECK(cpp_identifier("a__b") == "a_b");
  CHECK(cpp_identifier("_Big") == "x_Big");
  CHECK(cpp_identifier("Product") == "Product");
}

TEST_CASE("renamings are deterministic and each one is reported") {
  Diagnostics diag;
  const OntologyModel m = build_model({read_turtle(ezs_test::data("names.ttl"))}, diag);
  const CppNames names = assign_cpp_names(m);
  CHECK(names.properties.at(N + "operator").name == "operator_");
  CHECK(names.classes.at(N + "class").name == "class_");
  CHECK(names.classes.at(N + "Gripper-Finger").name == "Gripper_Finger");
  CHECK(names.classes.at(N + "2nd").name == "_2nd");
  // n:Part is both a class and a property: the class keeps the name.
  CHECK(m.classes.count(N + "Part") == 1);
  CHECK(names.members.at(N + "Part") == "Part_property");
  // n:links and other:links share one member scope on parameters.
  CHECK(names.members.at(N + "links") == "links");
  CHECK(names.members.at("http://example.org/other.owl#links") == "other_links");
  const std::vector<std::string> expected = {
      "class naming:2nd is naming::_2nd (not a valid C++ identifier)",
      "class naming:Gripper-Finger is naming::Gripper_Finger (not a valid C++ identifier)",
      "class naming:class is naming::class_ (a C++ keyword)",
      "property naming:Part is naming::Part_property (clashes with another name in namespace naming)",
      "property naming:operator is naming::operator_ (a C++ keyword)",
      "property other:links is the member .other_links() (.links() is naming:links)",
  };
  CHECK(names.renamings == expected);
  CHECK(assign_cpp_names(m).renamings == names.renamings);
}
