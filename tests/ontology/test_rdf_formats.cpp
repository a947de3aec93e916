// Which syntax a file is in is read from its content; every supported syntax gives the same triples; a file
// in a syntax ezskiros does not read is refused with what it looks like; imports are found in any syntax.
#include <doctest/doctest.h>

#include "../test_support.hpp"
#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/input_file.hpp"
#include "ezskiros/ontology/ontology_loader.hpp"
#include "ezskiros/ontology/rdf_file.hpp"
#include "ezskiros/ontology/rdf_format.hpp"
#include "rdf_isomorphism.hpp"

using namespace ezs::ontology;

namespace {

const std::string kTurtle = R"(@prefix owl: <http://www.w3.org/2002/07/owl#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
<http://ex.org/o> a owl:Ontology .
<http://ex.org/o#Cup> a owl:Class ; rdfs:subClassOf <http://ex.org/o#Thing> .
)";
const std::string kNTriples =
    "<http://ex.org/o> <http://www.w3.org/1999/02/22-rdf-syntax-ns#type> <http://www.w3.org/2002/07/owl#Ontology> .\n"
    "<http://ex.org/o#Cup> <http://www.w3.org/1999/02/22-rdf-syntax-ns#type> "
    "<http://www.w3.org/2002/07/owl#Class> .\n"
    "<http://ex.org/o#Cup> <http://www.w3.org/2000/01/rdf-schema#subClassOf> <http://ex.org/o#Thing> .\n";
const std::string kRdfXml = R"(<?xml version="1.0"?>
<rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#" xmlns:owl="http://www.w3.org/2002/07/owl#"
         xmlns:rdfs="http://www.w3.org/2000/01/rdf-schema#">
  <owl:Ontology rdf:about="http://ex.org/o"/>
  <owl:Class rdf:about="http://ex.org/o#Cup"><rdfs:subClassOf rdf:resource="http://ex.org/o#Thing"/></owl:Class>
</rdf:RDF>
)";

std::string refusal(const std::string& path) {
  try {
    (void)read_rdf_file(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST_CASE("the syntax is read from the content, whatever the extension") {
  ezs_test::TempDir dir("formats");
  dir.write("turtle.owl", kTurtle);  // Turtle under an RDF/XML name
  dir.write("xml.ttl", kRdfXml);     // and the other way round
  dir.write("lines.nt", kNTriples);
  dir.write("lines.txt", kNTriples);
  dir.write("quads.nq", kNTriples + "<http://ex.org/a> <http://ex.org/p> <http://ex.org/b> <http://ex.org/g> .\n");
  dir.write("quads.data", "<http://ex.org/a> <http://ex.org/p> <http://ex.org/b> <http://ex.org/g> .\n" + kNTriples);
  dir.write("graphs.trig", kTurtle + "<http://ex.org/g> { <http://ex.org/a> <http://ex.org/p> <http://ex.org/b> . }\n");
  dir.write("graphs.data", "{ " + kNTriples + " }\n");
  const RdfGraph expected = read_rdf_text(kNTriples, "expected.nt", RdfFormat::n_triples);
  CHECK(detect_rdf_format(kTurtle, "turtle.owl") == RdfFormat::turtle);
  CHECK(detect_rdf_format(kRdfXml, "xml.ttl") == RdfFormat::rdf_xml);
  CHECK(detect_rdf_format(kNTriples, "lines.nt") == RdfFormat::n_triples);
  CHECK(detect_rdf_format("{ <a> <b> <c> . }", "g") == RdfFormat::trig);
  CHECK(detect_rdf_format("Prefix(:=<http://ex.org/>)\nOntology(<http://ex.org/o>)", "x.owl") ==
        RdfFormat::owl_functional);
  for (const char* name :
       {"turtle.owl", "xml.ttl", "lines.nt", "lines.txt", "quads.nq", "quads.data", "graphs.trig", "graphs.data"}) {
    CAPTURE(name);
    const RdfGraph g = read_rdf_file(dir.file(name));
    CHECK(ezs_test::graph_difference(g, expected) == "");
  }
  CHECK(read_rdf_file(dir.file("quads.nq")).named_graph_triples == 1);
  CHECK(read_rdf_file(dir.file("graphs.trig")).named_graph_triples == 1);
  CHECK(read_rdf_file(dir.file("lines.nt")).named_graph_triples == 0);
}

TEST_CASE("statements in named graphs are reported as ignored") {
  ezs_test::TempDir dir("formats_graphs");
  dir.write("o.nq", kNTriples + "<http://ex.org/a> <http://ex.org/p> <http://ex.org/b> <http://ex.org/g> .\n");
  Diagnostics diag;
  LoadOptions opt;
  opt.files = {dir.file("o.nq")};
  (void)load_graphs(opt, diag);
  REQUIRE(diag.warnings().size() == 1);
  CHECK(diag.warnings()[0] ==
        dir.file("o.nq") + ": warning: 1 statements in named graphs ignored: ezskiros reads the default graph");
}

TEST_CASE("a file in a syntax ezskiros does not read is refused with what it looks like") {
  ezs_test::TempDir dir("formats_other");
  dir.write("m.owl", "# exported\nPrefix: : <http://ex.org/>\nOntology: <http://ex.org/o>\n");
  dir.write("j.owl", "\n  { \"@context\": {} }\n");
  dir.write("robot.owl", "<?xml version=\"1.0\"?>\n<robot name=\"ur5\">\n</robot>\n");
  dir.write("bad.nt", "<http://ex.org/a> <http://ex.org/p> ex:b .\n");
  CHECK(refusal(dir.file("m.owl")) ==
        dir.file("m.owl") +
            ":2: error: this looks like OWL Manchester Syntax ('Prefix:'), which ezskiros does not read; convert it to "
            "Turtle, RDF/XML or OWL Functional Syntax (e.g. with ROBOT or Protege)");
  CHECK(refusal(dir.file("j.owl")) == dir.file("j.owl") +
                                          ":2: error: this looks like JSON (JSON-LD?), which ezskiros does not read; "
                                          "convert it to Turtle or RDF/XML");
  CHECK(refusal(dir.file("robot.owl")) == dir.file("robot.owl") +
                                              ":2: error: not RDF/XML: the root element <robot> has no namespace (a "
                                              "URDF robot description?); an ontology's root is rdf:RDF");
  CHECK(refusal(dir.file("bad.nt")).rfind(dir.file("bad.nt") + ":1: error: not valid N-Triples: ", 0) == 0);
}

TEST_CASE("an import is found by file name in any syntax, or by the ontology IRI a file declares") {
  ezs_test::TempDir dir("formats_imports");
  const std::string importer = R"(@prefix owl: <http://www.w3.org/2002/07/owl#> .
<http://ex.org/top> a owl:Ontology ; owl:imports <http://ex.org/o> .
)";
  dir.write("top.ttl", importer);
  std::filesystem::create_directories(dir.path / "by_name");
  std::filesystem::create_directories(dir.path / "by_iri");
  dir.write("by_name/o.nt", kNTriples);     // the IRI's last segment, another extension
  dir.write("by_iri/copy.rdf", kRdfXml);    // another name: found by the IRI it declares
  dir.write("by_iri/broken.ttl", "@@@\n");  // unreadable files on the way are skipped
  for (const char* sub : {"by_name", "by_iri"}) {
    CAPTURE(sub);
    Diagnostics diag;
    LoadOptions opt;
    opt.files = {dir.file("top.ttl")};
    opt.search_path = {dir.file(sub)};
    const auto graphs = load_graphs(opt, diag);
    REQUIRE(graphs.size() == 2);
    CHECK(graphs[1].file == dir.file(std::string(sub) + (std::string(sub) == "by_name" ? "/o.nt" : "/copy.rdf")));
    CHECK(diag.warnings().empty());
  }
}

TEST_CASE("OWL Functional Syntax and OWL/XML give the triples the OWL 2 mapping to RDF prescribes") {
  const RdfGraph expected = read_rdf_file(ezs_test::data("owl2/workcell.ttl"));
  for (const char* file : {"owl2/workcell.ofn", "owl2/workcell.owx"}) {
    CAPTURE(file);
    const std::string path = ezs_test::data(file);
    const RdfGraph g = read_rdf_file(path);
    CHECK(ezs_test::graph_difference(g, expected) == "");
  }
  // By content: the same text under an RDF/XML name is still OWL Functional Syntax.
  ezs_test::TempDir dir("formats_owl2");
  dir.write("functional.owl", read_input_file(ezs_test::data("owl2/workcell.ofn"), 1 << 20));
  CHECK(ezs_test::graph_difference(read_rdf_file(dir.file("functional.owl")), expected) == "");
}

TEST_CASE("OWL Functional Syntax and OWL/XML errors name the file and line") {
  ezs_test::TempDir dir("formats_owl2_errors");
  const std::string head = "Prefix(:=<http://ex.org/o#>)\nOntology(<http://ex.org/o>\n";
  dir.write("axiom.ofn", head + "  SubClassOf(:A :B)\n  SubClassOfx(:A :B)\n)\n");
  dir.write("prefix.ofn", head + "  SubClassOf(:A ex:B)\n)\n");
  dir.write("open.ofn", head + "  SubClassOf(:A :B\n");
  dir.write("arity.ofn", head + "\n  ObjectPropertyDomain(:p)\n)\n");
  std::string deep = head + "SubClassOf(:A ";
  for (int i = 0; i < 200; ++i) deep += "ObjectComplementOf(";
  dir.write("deep.ofn", deep + ":B" + std::string(200, ')') + "))\n");
  dir.write("other.owx",
            "<?xml version=\"1.0\"?>\n<Ontology xmlns=\"http://www.w3.org/2002/07/owl#\">\n"
            "  <Declaration><Class IRI=\"http://ex.org/A\"/></Declaration>\n"
            "  <x:Thing xmlns:x=\"http://ex.org/x\"/>\n</Ontology>\n");
  CHECK(refusal(dir.file("axiom.ofn")) == dir.file("axiom.ofn") + ":4: error: 'SubClassOfx' is not an OWL 2 axiom");
  CHECK(refusal(dir.file("prefix.ofn")) ==
        dir.file("prefix.ofn") + ":3: error: not valid OWL Functional Syntax: undeclared prefix in 'ex:B'");
  CHECK(refusal(dir.file("open.ofn")) ==
        dir.file("open.ofn") +
            ":4: error: not valid OWL Functional Syntax: the end of the file inside SubClassOf(...)");
  CHECK(refusal(dir.file("arity.ofn")) ==
        dir.file("arity.ofn") + ":4: error: ObjectPropertyDomain takes 2 arguments, not 1");
  CHECK(refusal(dir.file("deep.ofn")) ==
        dir.file("deep.ofn") +
            ":3: error: not valid OWL Functional Syntax: expressions nested more than 128 deep (docs/hardening.md, "
            "\"Limits\")");
  CHECK(refusal(dir.file("other.owx")) ==
        dir.file("other.owx") + ":4: error: not valid OWL/XML: element <Thing> is not in the OWL namespace");
}

TEST_CASE("an ontology in OWL Functional Syntax loads into the model like any other") {
  Diagnostics diag;
  LoadOptions opt;
  opt.files = {ezs_test::data("owl2/workcell.ofn"), ezs_test::data("owl2/workcell.owx")};
  opt.search_path = {};
  // workcell imports <http://ex.org/base>: give it, so the import resolves among the files given.
  ezs_test::TempDir dir("formats_owl2_load");
  dir.write("base.ofn", "Ontology(<http://ex.org/base>)\n");
  opt.files.push_back(dir.file("base.ofn"));
  const OntologyModel m = load_ontology(opt, diag);
  CHECK(m.classes.count("http://ex.org/workcell#Arm") == 1);
  CHECK(m.properties.count("http://ex.org/workcell#hasPart") == 1);
}
