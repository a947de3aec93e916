// The bad-input corpus: malformed and hostile files, each with the exact error it must give. None may crash,
// hang or allocate without bound (the sanitizer run of the suite runs these too).
#include <doctest/doctest.h>

#include <fstream>
#include <string>

#include "../codegen/test_support.hpp"
#include "ezskiros/codegen/generate.hpp"
#include "ezskiros/codegen/ontology_loader.hpp"

#include <sstream>
#include "ezskiros/codegen/rdf_xml_reader.hpp"
#include "ezskiros/codegen/turtle_reader.hpp"
#include "ezskiros/runtime/task.hpp"

using namespace ezs::codegen;

namespace {
std::string bad(const std::string& name) { return std::string(EZS_BAD_INPUTS) + "/" + name; }
std::string load_error(const std::vector<std::string>& files, const std::vector<std::string>& search = {}) {
  Diagnostics diag;
  try {
    (void)load_ontology({files, search}, diag);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("truncated, binary, invalid UTF-8") {
  CHECK(load_error({bad("truncated.owl")}) == bad("truncated.owl") + ":15: error: not well-formed XML: Couldn't find end of Start Tag rdf line 15");
  CHECK(load_error({bad("binary.ttl")}) == bad("binary.ttl") + ":1: error: not Turtle: the file contains a NUL byte (binary data?)");
  CHECK(load_error({bad("invalid_utf8.ttl")}) == bad("invalid_utf8.ttl") + ":2: error: not valid Turtle: invalid UTF-8 continuation 0x28");
}

TEST_CASE("entity expansion and external entities are refused") {
  CHECK(load_error({bad("billion_laughs.owl")}) == bad("billion_laughs.owl") + ":1: error: not well-formed XML: Detected an entity reference loop");
  CHECK(load_error({bad("xxe.owl")}) == bad("xxe.owl") + ":2: error: external entity 'secret' refused (ezskiros loads no external entities)");
  CHECK(load_error({bad("external_dtd.owl")}) ==
        bad("external_dtd.owl") + ":1: error: external DTD 'http://example.org/evil.dtd' refused (ezskiros loads no external DTD)");
}

TEST_CASE("cycles: in subClassOf an error, in imports they terminate") {
  CHECK(load_error({bad("self_cycle.ttl")}) == bad("self_cycle.ttl") + ":5: error: cycle in rdfs:subClassOf: self:A ⊑ self:B ⊑ self:A");
  Diagnostics diag;
  CHECK(load_graphs({{bad("cycle/a.owl")}, {bad("cycle")}}, diag).size() == 2);
}

TEST_CASE("deeply nested XML: refused at a bounded depth, in ontologies and task files") {
  std::string owl = "<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\" xmlns:e=\"http://e/#\">";
  for (int i = 0; i < 100000; ++i) owl += "<e:p>";
  CHECK_THROWS_WITH_AS((void)read_rdf_xml_text(owl, "deep.owl"),
                       doctest::Contains("deep.owl:1: error: not well-formed XML: Excessive depth in document: 256"), InputError);
  std::string task = "<task name=\"t\">";
  for (int i = 0; i < 100000; ++i) task += "<sequence>";
  CHECK_THROWS_WITH_AS((void)ezs::runtime::read_task_text(task, "deep.xml"), doctest::Contains("deep.xml:1: error: not well-formed XML: Excessive depth"),
                       InputError);
}

TEST_CASE("huge literals load; 1 MB identifiers are refused") {
  const std::string big(1 << 20, 'x');
  const RdfGraph g = read_turtle_text("@prefix e: <http://e/#> .\ne:a e:comment \"" + big + "\" .\n", "big.ttl");
  REQUIRE(g.triples.size() == 1);
  CHECK(g.triples[0].object.value.size() == big.size());
  ezs_test::TempDir dir("long_iri");
  dir.write("long.ttl", "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n<http://e/#" + big + "> a owl:Class .\n");
  CHECK(load_error({dir.file("long.ttl")}) == dir.file("long.ttl") + ":2: error: an IRI of 1048586 bytes is longer than ezskiros accepts (8192)");
}

TEST_CASE("fuzz regression: a typing axiom naming a W3C IRI that is no class (mangled namespaces)") {
  // Found by fuzz_rdf_xml: the owl: and xsd: namespaces mangled, so a range named no class the model had and
  // the header writer threw std::out_of_range. Now: a warning, and the axiom constrains nothing.
  ezs_test::TempDir dir("fuzz_w3c");
  const std::string out = dir.path.string();
  std::ostringstream o, e;
  const int rc = ezs::codegen::generator_main({"--owl", bad("fuzz/rdf_xml_domain_not_a_class.owl"), "--out", out, "--quiet"}, o, e);
  CHECK(rc == 0);
  CHECK(e.str().find("warning: <http://www.w3.org/2000/XMLSchema#float> is used as a class but is none; it constrains nothing") !=
        std::string::npos);
}

TEST_CASE("deeply nested Turtle: refused before the reader recurses, in ontologies and scenes") {
  for (const char* open : {"[ e:p ", "( "}) {
    CAPTURE(open);
    std::string ttl = "@prefix e: <http://e/#> .\ne:a e:p\n";
    for (int i = 0; i < 20000; ++i) ttl += open;
    CHECK_THROWS_WITH_AS((void)read_turtle_text(ttl, "deep.ttl"),
                         "deep.ttl:3: error: blank nodes and collections nested more than 128 deep "
                         "(docs/hardening.md, \"Limits\")",
                         InputError);
  }
  // Brackets inside strings, IRIs and comments are not nesting.
  std::string quoted = "@prefix e: <http://e/#> .\n# [[[[ (((( \ne:a e:p \"" + std::string(500, '[') + "\" , \"\"\"" +
                       std::string(500, '(') + "\"\"\" , <http://e/#" + std::string(200, '(') + "> .\n";
  CHECK(read_turtle_text(quoted, "quoted.ttl").triples.size() == 3);
}

TEST_CASE("a task file with entity declarations is refused before any expansion") {
  CHECK_THROWS_WITH_AS((void)ezs::runtime::read_task(bad("entity_task.xml")),
                       (bad("entity_task.xml") +
                        ":3: error: task files take no entity declarations (<!ENTITY ...>): write the values out")
                           .c_str(),
                       InputError);
}
