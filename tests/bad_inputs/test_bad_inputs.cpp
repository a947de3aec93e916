// The bad-input corpus: malformed and hostile files, each with the exact error it must give. None may crash,
// hang or allocate without bound (the sanitizer run of the suite runs these too).
#include <doctest/doctest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../command_runner.hpp"
#include "../test_support.hpp"
#include "ezskiros/app/gen_command.hpp"
#include "ezskiros/ontology/input_file.hpp"
#include "ezskiros/ontology/ontology_loader.hpp"

#include <sstream>
#include "ezskiros/ontology/ontology_builder.hpp"
#include "ezskiros/ontology/rdf_xml_reader.hpp"
#include "ezskiros/ontology/turtle_reader.hpp"
#include "ezskiros/runtime/scene_io.hpp"
#include "ezskiros/runtime/task.hpp"
#include "ezskiros/runtime/world_model.hpp"

using namespace ezs::ontology;

namespace {
std::string bad(const std::string& name) {
  return std::string(EZS_BAD_INPUTS) + "/" + name;
}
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
  CHECK(load_error({bad("truncated.owl")}) ==
        bad("truncated.owl") + ":15: error: not well-formed XML: Couldn't find end of Start Tag rdf line 15");
  CHECK(load_error({bad("binary.ttl")}) ==
        bad("binary.ttl") + ":1: error: not Turtle: the file contains a NUL byte (binary data?)");
  CHECK(load_error({bad("invalid_utf8.ttl")}) ==
        bad("invalid_utf8.ttl") + ":2: error: not valid Turtle: invalid UTF-8 continuation 0x28");
}

TEST_CASE("entity expansion and external entities are refused") {
  CHECK(load_error({bad("billion_laughs.owl")}) ==
        bad("billion_laughs.owl") + ":1: error: not well-formed XML: Detected an entity reference loop");
  CHECK(load_error({bad("xxe.owl")}) ==
        bad("xxe.owl") + ":2: error: external entity 'secret' refused (ezskiros loads no external entities)");
  CHECK(load_error({bad("external_dtd.owl")}) ==
        bad("external_dtd.owl") +
            ":1: error: external DTD 'http://example.org/evil.dtd' refused (ezskiros loads no external DTD)");
}

TEST_CASE("cycles: in subClassOf an error, in imports they terminate") {
  CHECK(load_error({bad("self_cycle.ttl")}) ==
        bad("self_cycle.ttl") + ":5: error: cycle in rdfs:subClassOf: self:A ⊑ self:B ⊑ self:A");
  Diagnostics diag;
  CHECK(load_graphs({{bad("cycle/a.owl")}, {bad("cycle")}}, diag).size() == 2);
}

TEST_CASE("deeply nested XML: refused at a bounded depth, in ontologies and task files") {
  std::string owl = "<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\" xmlns:e=\"http://e/#\">";
  for (int i = 0; i < 100000; ++i) owl += "<e:p>";
  CHECK_THROWS_WITH_AS((void)read_rdf_xml_text(owl, "deep.owl"),
                       doctest::Contains("deep.owl:1: error: not well-formed XML: Excessive depth in document: 256"),
                       InputError);
  std::string task = "<task name=\"t\">";
  for (int i = 0; i < 100000; ++i) task += "<sequence>";
  CHECK_THROWS_WITH_AS((void)ezs::runtime::read_task_text(task, "deep.xml"),
                       doctest::Contains("deep.xml:1: error: not well-formed XML: Excessive depth"), InputError);
}

TEST_CASE("huge literals load, 1 MB identifiers are refused") {
  const std::string big(1 << 20, 'x');
  const RdfGraph g = read_turtle_text("@prefix e: <http://e/#> .\ne:a e:comment \"" + big + "\" .\n", "big.ttl");
  REQUIRE(g.triples.size() == 1);
  CHECK(g.triples[0].object.value.size() == big.size());
  ezs_test::TempDir dir("long_iri");
  dir.write("long.ttl", "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n<http://e/#" + big + "> a owl:Class .\n");
  CHECK(load_error({dir.file("long.ttl")}) ==
        dir.file("long.ttl") + ":2: error: an IRI of 1048586 bytes is longer than ezskiros accepts (8192)");
}

TEST_CASE("fuzz regression: a typing axiom naming a W3C IRI that is no class (mangled namespaces)") {
  // Found by fuzz_rdf_xml: the owl: and xsd: namespaces mangled, so a range named no class the model had and
  // the header writer threw std::out_of_range. Now: a warning, and the axiom constrains nothing. (The
  // fuzzer's stray text inside node elements was removed: the reader now refuses it, as RDF/XML does.)
  ezs_test::TempDir dir("fuzz_w3c");
  const std::string out = dir.path.string();
  const auto run = ezs_test::run_command(
      ezs::app::gen_command(), {"--owl", bad("fuzz/rdf_xml_domain_not_a_class.owl"), "--out", out, "--quiet"});
  CHECK(run.code == 0);
  CHECK(
      run.err.find(
          "warning: <http://www.w3.org/2000/XMLSchema#float> is used as a class but is none; it constrains nothing") !=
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

TEST_CASE("inputs that are not files: a stream without end is read to its limit, a directory or a FIFO at once") {
  // /dev/zero was read whole into memory (for ever); now it is read one byte past the limit, then refused.
  CHECK_THROWS_WITH_AS((void)ezs::runtime::read_task("/dev/zero"),
                       "/dev/zero: error: a file of more than 16777216 bytes; the limit is 16777216 "
                       "(docs/hardening.md, \"Limits\")",
                       InputError);
  CHECK_THROWS_WITH_AS((void)read_input_file("/dev/urandom", 1000),
                       "/dev/urandom: error: a file of more than 1000 bytes; the limit is 1000 (docs/hardening.md, "
                       "\"Limits\")",
                       InputError);
  ezs_test::TempDir dir("not_files");
  CHECK_THROWS_WITH_AS((void)ezs::runtime::read_task(dir.path.string()),
                       (dir.path.string() + ": error: a directory, not a file").c_str(), InputError);
  // A FIFO nothing writes to: opening it waited for a writer; now it reads as empty.
  const std::string fifo = dir.file("fifo.xml");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THROWS_WITH_AS((void)ezs::runtime::read_task(fifo),
                       (fifo + ":1: error: not well-formed XML: Document is empty").c_str(), InputError);
  // A pipe with a writer is read as a file is (a shell's <(...)).
  int ends[2];
  REQUIRE(::pipe(ends) == 0);
  const std::string task = "<task name=\"t\"><skill type=\"pick\"/></task>";
  REQUIRE(::write(ends[1], task.data(), task.size()) == static_cast<ssize_t>(task.size()));
  ::close(ends[1]);
  CHECK(read_input_file("/dev/fd/" + std::to_string(ends[0]), 1000) == task);
  ::close(ends[0]);
}

TEST_CASE("limits: files, scenes and headers past their documented size are refused, naming the limit") {
  ezs_test::TempDir dir("limits");
  // A sparse file: refused from its size, before a byte is read.
  const std::string huge = dir.file("huge.ttl");
  std::ofstream{huge}.close();
  std::filesystem::resize_file(huge, (std::uintmax_t{64} << 20) + 1);
  CHECK(load_error({huge}) ==
        huge + ": error: a file of 67108865 bytes; the limit is 67108864 (docs/hardening.md, \"Limits\")");
  CHECK_THROWS_WITH_AS((void)ezs::runtime::read_task_text(std::string((std::size_t{16} << 20) + 1, ' '), "big.xml"),
                       "big.xml: error: a task file of 16777217 bytes; the limit is 16777216 (docs/hardening.md, "
                       "\"Limits\")",
                       InputError);

  // 200,001 subjects in one scene.
  std::string scene = "@prefix e: <http://e/#> .\n";
  for (int i = 0; i <= 200000; ++i) scene += "e:x" + std::to_string(i) + " e:p e:y .\n";
  const RdfGraph g = read_turtle_text(scene, "big.turtle");
  Diagnostics diag;
  const OntologyModel m = build_model({}, diag);
  ezs::runtime::WorldModel world(m);
  CHECK_THROWS_WITH_AS(ezs::runtime::add_scene_graph(world, g),
                       "big.turtle:200002: error: a scene of 200001 subjects; the limit is 200000 "
                       "(docs/hardening.md, \"Limits\")",
                       InputError);

  // A header of 20,001 classes, and a subclass chain 101 deep.
  auto gen_error = [&](const std::string& name, const std::string& ttl) {
    dir.write(name, ttl);
    const auto r = ezs_test::run_command(ezs::app::gen_command(),
                                         {"--owl", dir.file(name), "--out", dir.path.string(), "--quiet"});
    CHECK(r.code == ezs::app::exit_code::unusable_input);
    return r.err;
  };
  const std::string head =
      "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
      "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n@prefix e: <http://e/#> .\n";
  std::string many = head;
  for (int i = 0; i < 20001; ++i) many += "e:C" + std::to_string(i) + " a owl:Class .\n";
  CHECK(gen_error("many.ttl", many) == dir.file("many.ttl") +
                                           ": error: the ontology has 20001 classes and properties, too many for one "
                                           "header; the limit is 20000 (docs/hardening.md, \"Limits\")\n");
  std::string chain = head + "e:C0 a owl:Class .\n";
  for (int i = 1; i <= 100; ++i)
    chain += "e:C" + std::to_string(i) + " a owl:Class ; rdfs:subClassOf e:C" + std::to_string(i - 1) + " .\n";
  CHECK(gen_error("chain.ttl", chain) == dir.file("chain.ttl") +
                                             ": error: an rdfs:subClassOf chain 101 classes deep; the limit is 100 "
                                             "(docs/hardening.md, \"Limits\")\n");
  // A lattice `width` classes wide and `depth` deep, each class with two parents in the layer above.
  const auto lattice = [&](int width, int depth) {
    std::string ttl = head;
    for (int layer = 0; layer < depth; ++layer)
      for (int j = 0; j < width; ++j) {
        ttl += "e:L" + std::to_string(layer) + "_" + std::to_string(j) + " a owl:Class";
        if (layer > 0)
          ttl += " ; rdfs:subClassOf e:L" + std::to_string(layer - 1) + "_" + std::to_string(j) + ", e:L" +
                 std::to_string(layer - 1) + "_" + std::to_string((j + 1) % width);
        ttl += " .\n";
      }
    return ttl;
  };
  // 20 wide and 50 deep: 1,000 classes, but each is subsumed by up to 1,000, which the header's list of classes
  // with several parents would write out (ezs::set_joins).
  CHECK(gen_error("lattice.ttl", lattice(20, 50)) ==
        dir.file("lattice.ttl") +
            ": error: the classes with several parents are subsumed by more than 100000 classes in all; the limit is "
            "100000 (docs/hardening.md, \"Limits\")\n");
  // 4 wide: few classes subsume each, but the deepest reaches the top along 2^(depth - 1) paths, which g++ walks.
  // 16 deep it has 524,152 paths in all and is generated; 17 deep, 1,048,432, and it is refused.
  dir.write("narrow16.ttl", lattice(4, 16));
  CHECK(ezs_test::run_command(ezs::app::gen_command(),
                              {"--owl", dir.file("narrow16.ttl"), "--out", dir.path.string(), "--quiet"})
            .code == ezs::app::exit_code::ok);
  CHECK(gen_error("narrow17.ttl", lattice(4, 17)) ==
        dir.file("narrow17.ttl") +
            ": error: the classes reach their ancestors along more than 1000000 rdfs:subClassOf paths in all (classes "
            "with several parents, stacked); the limit is 1000000 (docs/hardening.md, \"Limits\")\n");
}

TEST_CASE("a chain of 100,000 owl:equivalentClass statements is one class") {
  std::string ttl = "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n@prefix e: <http://e/#> .\n";
  for (int i = 100000; i > 0; --i)
    ttl += "e:C" + std::to_string(i) + " a owl:Class ; owl:equivalentClass e:C" + std::to_string(i - 1) + " .\n";
  Diagnostics diag;
  const OntologyModel m = build_model({read_turtle_text(ttl, "chain.ttl")}, diag);
  CHECK(m.canonical("http://e/#C77777") == m.canonical("http://e/#C5"));
}
