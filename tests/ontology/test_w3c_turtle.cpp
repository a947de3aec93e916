// The W3C RDF 1.1 Turtle test suite (../shared/w3c-rdf-tests/rdf-turtle; skipped when absent), driven by its
// own manifest, read with the reader under test: every positive syntax and evaluation test is accepted, every
// negative one refused. (Comparing the evaluation tests' triples with their .nt results is not done here.)
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/turtle_reader.hpp"

using namespace ezs::ontology;

namespace {

const std::string kSuite = std::string(EZS_SHARED_DIR) + "/../w3c-rdf-tests/rdf-turtle";
const std::string RDF = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
const std::string MF = "http://www.w3.org/2001/sw/DataAccess/tests/test-manifest#";
const std::string RDFT = "http://www.w3.org/ns/rdftest#";

// Accepted by the suite, refused here on purpose: a literal holding U+0000 would put a NUL into generated C++
// and into messages, and a file holding a NUL byte is refused as binary data (docs/hardening.md).
const std::set<std::string> kRefusedOnPurpose = {"LITERAL1_all_controls.ttl", "LITERAL1_ascii_boundaries.ttl",
                                                 "LITERAL2_ascii_boundaries.ttl", "LITERAL_LONG1_ascii_boundaries.ttl",
                                                 "LITERAL_LONG2_ascii_boundaries.ttl"};

struct Case {
  std::string type, action;
};

std::map<std::string, Case> manifest() {
  const RdfGraph g = read_turtle(kSuite + "/manifest.ttl");
  std::map<std::string, Case> tests;
  for (const auto& t : g.triples) {
    if (t.predicate.value == RDF + "type" && t.object.value.rfind(RDFT, 0) == 0)
      tests[t.subject.value].type = t.object.value.substr(RDFT.size());
    else if (t.predicate.value == MF + "action")
      tests[t.subject.value].action = std::filesystem::path(t.object.value).filename().string();
  }
  return tests;
}

bool accepted(const std::string& file, std::string& why) {
  try {
    (void)read_turtle(kSuite + "/" + file);
    return true;
  } catch (const InputError& e) {
    why = e.what();
    return false;
  }
}

}  // namespace

TEST_CASE("W3C Turtle suite: positive tests accepted, negative tests refused") {
  if (!std::filesystem::exists(kSuite + "/manifest.ttl")) {
    std::fprintf(stderr, "../shared/w3c-rdf-tests is absent: skipped\n");
    std::exit(77);
  }
  const auto tests = manifest();
  REQUIRE(tests.size() == 313);
  std::map<std::string, int> passed, total;
  for (const auto& entry : tests) {
    const Case& c = entry.second;  // not a structured binding: clang 14 cannot capture one (CAPTURE's lambda)
    CAPTURE(c.action);
    const bool positive = c.type == "TestTurtlePositiveSyntax" || c.type == "TestTurtleEval";
    std::string why;
    const bool ok = accepted(c.action, why);
    ++total[c.type];
    if (kRefusedOnPurpose.count(c.action) != 0) {
      CHECK_FALSE(ok);
      ++passed[c.type];
      continue;
    }
    if (positive) {
      CHECK_MESSAGE(ok, why);
    } else {
      CHECK_MESSAGE(!ok, "accepted, but the suite says it is not Turtle");
    }
    passed[c.type] += ok == positive ? 1 : 0;
  }
  for (const auto& [type, n] : total) MESSAGE(type << ": " << passed[type] << " of " << n);
}
