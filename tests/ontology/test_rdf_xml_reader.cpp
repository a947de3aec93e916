#include "ezskiros/ontology/rdf_xml_reader.hpp"

#include <doctest/doctest.h>

#include <algorithm>

#include "../test_support.hpp"
#include "ezskiros/ontology/diagnostics.hpp"

using namespace ezs::ontology;

namespace {
bool has(const RdfGraph& g, const std::string& s, const std::string& p, const std::string& o) {
  return std::any_of(g.triples.begin(), g.triples.end(), [&](const Triple& t) {
    return t.subject.value == s && t.predicate.value == p && t.object.value == o;
  });
}
const std::string kRdfType = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type";
const std::string kSubClass = "http://www.w3.org/2000/01/rdf-schema#subClassOf";
}  // namespace

TEST_CASE("RDF/XML: rdf:about, rdf:ID, xml:base and DTD entities resolve to full IRIs") {
  const RdfGraph g = read_rdf_xml(ezs_test::data("base.owl"));
  CHECK(has(g, "http://example.org/base.owl#Thing1", kRdfType, "http://www.w3.org/2002/07/owl#Class"));
  CHECK(has(g, "http://example.org/base.owl#Gadget", kSubClass, "http://example.org/base.owl#Thing1"));
  CHECK(has(g, "http://example.org/base.owl#MultiTool", kSubClass, "http://example.org/base.owl#Tool"));
}

TEST_CASE("RDF/XML: triples carry the line of their element") {
  const RdfGraph g = read_rdf_xml(ezs_test::data("base.owl"));
  const auto it = std::find_if(g.triples.begin(), g.triples.end(), [](const Triple& t) {
    return t.subject.value == "http://example.org/base.owl#Gadget" && t.predicate.value == kSubClass;
  });
  REQUIRE(it != g.triples.end());
  CHECK(it->line == 15);
}

TEST_CASE("RDF/XML: lines past 65,535 are the lines written (libxml2 keeps 16 bits of a line in its nodes)") {
  std::string text = "<?xml version=\"1.0\"?>\n";
  for (int i = 0; i < 70000; ++i) text += "<!-- a comment -->\n";
  text +=
      "<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\" xmlns:ex=\"http://e/#\">\n"
      "  <rdf:Description rdf:about=\"http://e/#a\">\n    <ex:p rdf:resource=\"http://e/#b\"/>\n"
      "  </rdf:Description>\n  <rdf:Description rdf:about=\"http://e/#c\"><ex:q>1</ex:q></rdf:Description>\n"
      "</rdf:RDF>\n";
  const RdfGraph g = read_rdf_xml_text(text, "long.owl");
  const auto line_of = [&](const std::string& p) {
    const auto it =
        std::find_if(g.triples.begin(), g.triples.end(), [&](const Triple& t) { return t.predicate.value == p; });
    return it == g.triples.end() ? -1 : it->line;
  };
  CHECK(line_of("http://e/#p") == 70004);
  CHECK(line_of("http://e/#q") == 70006);
  std::string owl = "<?xml version=\"1.0\"?>\n";
  for (int i = 0; i < 70000; ++i) owl += "<!-- a comment -->\n";
  owl += "<Ontology xmlns=\"http://www.w3.org/2002/07/owl#\">\n  <x:Thing xmlns:x=\"http://ex.org/x\"/>\n</Ontology>\n";
  try {
    (void)read_rdf_xml_text(owl, "long.owx");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          "long.owx:70003: error: not valid OWL/XML: element <Thing> is not in the OWL namespace");
  }
}

TEST_CASE("RDF/XML: a literal keeps its datatype, parseType Collection becomes an rdf:List") {
  const std::string text = R"(<?xml version="1.0"?>
<rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#" xmlns:ex="http://e/#">
  <rdf:Description rdf:about="http://e/#a">
    <ex:w rdf:datatype="http://www.w3.org/2001/XMLSchema#float">1.5</ex:w>
    <ex:l rdf:parseType="Collection"><rdf:Description rdf:about="http://e/#x"/><rdf:Description rdf:about="http://e/#y"/></ex:l>
  </rdf:Description>
</rdf:RDF>)";
  const RdfGraph g = read_rdf_xml_text(text, "mem.owl");
  const auto w = std::find_if(g.triples.begin(), g.triples.end(),
                              [](const Triple& t) { return t.predicate.value == "http://e/#w"; });
  REQUIRE(w != g.triples.end());
  CHECK(w->object.value == "1.5");
  CHECK(w->object.datatype == "http://www.w3.org/2001/XMLSchema#float");
  const auto firsts = std::count_if(g.triples.begin(), g.triples.end(), [](const Triple& t) {
    return t.predicate.value == "http://www.w3.org/1999/02/22-rdf-syntax-ns#first";
  });
  CHECK(firsts == 2);
}

TEST_CASE("RDF/XML: not well-formed XML is an error with file and line") {
  try {
    (void)read_rdf_xml(ezs_test::data("malformed.owl"));
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(e.where().line == 5);
    CHECK(std::string(e.what()) ==
          ezs_test::data("malformed.owl") +
              ":5: error: not well-formed XML: Opening and ending tag mismatch: Class line 4 and Clas");
  }
}

TEST_CASE("RDF/XML: an external entity is refused, not fetched") {
  const std::string text = R"(<?xml version="1.0"?>
<!DOCTYPE rdf:RDF [ <!ENTITY ext SYSTEM "file:///etc/passwd"> ]>
<rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#" xmlns:ex="http://e/#">
  <rdf:Description rdf:about="http://e/#a"><ex:p>&ext;</ex:p></rdf:Description>
</rdf:RDF>)";
  CHECK_THROWS_WITH_AS((void)read_rdf_xml_text(text, "ext.owl"),
                       "ext.owl:2: error: external entity 'ext' refused (ezskiros loads no external entities)",
                       InputError);
}

TEST_CASE("RDF/XML: a missing file is an error naming it") {
  CHECK_THROWS_WITH_AS((void)read_rdf_xml("/nonexistent/x.owl"), "/nonexistent/x.owl: error: cannot open file",
                       InputError);
}
