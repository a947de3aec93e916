// The W3C RDF 1.1 test suites for Turtle, N-Triples and RDF/XML (../shared/w3c-rdf-tests, from w3c/rdf-tests;
// skipped when absent), each driven by its own manifest and read with the readers under test, with the
// suite's assumed base IRI: every positive syntax test is accepted, every negative one refused with its
// file and a line, and every evaluation test's triples are isomorphic to its expected N-Triples.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/input_file.hpp"
#include "ezskiros/ontology/limits.hpp"
#include "ezskiros/ontology/rdf_file.hpp"
#include "rdf_isomorphism.hpp"

using namespace ezs::ontology;

namespace {

const std::string kSuites = std::string(EZS_SHARED_DIR) + "/../w3c-rdf-tests/";
const std::string RDF = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
const std::string MF = "http://www.w3.org/2001/sw/DataAccess/tests/test-manifest#";
const std::string RDFT = "http://www.w3.org/ns/rdftest#";

// Accepted by the Turtle suite, refused here on purpose: a literal holding U+0000 would put a NUL into
// generated C++ and into messages, and a file holding a NUL byte is refused as binary data
// (docs/hardening.md). The N-Triples suite's literal_all_controls.nt is the same file.
const std::set<std::string> kRefusedOnPurpose = {
    "LITERAL1_all_controls.ttl",          "LITERAL1_ascii_boundaries.ttl",      "LITERAL2_ascii_boundaries.ttl",
    "LITERAL_LONG1_ascii_boundaries.ttl", "LITERAL_LONG2_ascii_boundaries.ttl", "literal_all_controls.nt",
    "literal_ascii_boundaries.nt"};

struct Case {
  std::string type, action, result;  // action and result: paths relative to the suite
};

struct Suite {
  std::string dir;  // under kSuites
  RdfFormat format;
  std::size_t tests;  // how many the manifest defines
};

std::string base_of(const std::string& dir) {
  return "https://w3c.github.io/rdf-tests/rdf/rdf11/" + dir + "/";
}

std::map<std::string, Case> manifest(const Suite& suite) {
  const std::string path = kSuites + suite.dir + "/manifest.ttl";
  const std::string base = base_of(suite.dir);
  const RdfGraph g =
      read_rdf_text(read_input_file(path, limits::input_bytes), path, RdfFormat::turtle, base + "manifest.ttl");
  std::map<std::string, Case> tests;
  auto relative = [&](const std::string& iri) { return iri.rfind(base, 0) == 0 ? iri.substr(base.size()) : iri; };
  for (const auto& t : g.triples) {
    if (t.predicate.value == RDF + "type" && t.object.value.rfind(RDFT, 0) == 0)
      tests[t.subject.value].type = t.object.value.substr(RDFT.size());
    else if (t.predicate.value == MF + "action")
      tests[t.subject.value].action = relative(t.object.value);
    else if (t.predicate.value == MF + "result")
      tests[t.subject.value].result = relative(t.object.value);
  }
  return tests;
}

RdfGraph read(const Suite& suite, const std::string& file, RdfFormat format) {
  const std::string path = kSuites + suite.dir + "/" + file;
  return read_rdf_text(read_input_file(path, limits::input_bytes), path, format, base_of(suite.dir) + file);
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void run(const Suite& suite) {
  if (!std::filesystem::exists(kSuites + suite.dir + "/manifest.ttl")) {
    std::fprintf(stderr, "../shared/w3c-rdf-tests/%s is absent: skipped\n", suite.dir.c_str());
    std::exit(77);
  }
  const auto tests = manifest(suite);
  REQUIRE(tests.size() == suite.tests);
  std::map<std::string, int> passed, total;
  for (const auto& entry : tests) {
    const Case& c = entry.second;  // not a structured binding: clang 14 cannot capture one (CAPTURE's lambda)
    CAPTURE(c.action);
    const bool positive = !(ends_with(c.type, "NegativeSyntax") || ends_with(c.type, "NegativeEval"));
    ++total[c.type];
    std::string why;
    bool ok = false;
    try {
      const RdfGraph g = read(suite, c.action, suite.format);
      ok = true;
      if (!c.result.empty() && positive) {
        why = ezs_test::graph_difference(g, read(suite, c.result, RdfFormat::n_triples));
        ok = why.empty();
      }
    } catch (const InputError& e) {
      why = e.what();
      // A refusal names the file it refused and a line in it.
      CHECK(e.where().file == kSuites + suite.dir + "/" + c.action);
      CHECK(e.where().line > 0);
    }
    if (kRefusedOnPurpose.count(std::filesystem::path(c.action).filename().string()) != 0) {
      CHECK_FALSE(ok);
      CHECK_MESSAGE(why.find("NUL") != std::string::npos, why);
      ++passed[c.type];
      continue;
    }
    if (positive) {
      CHECK_MESSAGE(ok, why);
    } else {
      CHECK_MESSAGE(!ok, "accepted, but the suite says it is not " << std::string(format_name(suite.format)));
    }
    passed[c.type] += ok == positive ? 1 : 0;
  }
  for (const auto& [type, n] : total) MESSAGE(type << ": " << passed[type] << " of " << n);
}

}  // namespace

TEST_CASE("W3C Turtle suite: syntax tests accepted or refused, evaluation tests give the expected triples") {
  run({"rdf-turtle", RdfFormat::turtle, 313});
}

TEST_CASE("W3C N-Triples suite: positive syntax tests accepted, negative ones refused") {
  run({"rdf-n-triples", RdfFormat::n_triples, 70});
}

TEST_CASE("W3C RDF/XML suite: negative syntax tests refused, evaluation tests give the expected triples") {
  run({"rdf-xml", RdfFormat::rdf_xml, 166});
}
