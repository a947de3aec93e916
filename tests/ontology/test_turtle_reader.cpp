#include "ezskiros/ontology/turtle_reader.hpp"

#include <doctest/doctest.h>

#include <algorithm>

#include "../test_support.hpp"
#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/utf8.hpp"

using namespace ezs::ontology;

TEST_CASE("Turtle: prefixed names expand, literals keep datatypes, statements know their line") {
  const std::string text =
      "@prefix ex: <http://e/#> .\n"
      "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n"
      "ex:a ex:p ex:b .\n"
      "ex:a ex:w \"2.5\"^^xsd:float .\n";
  const RdfGraph g = read_turtle_text(text, "mem.ttl");
  REQUIRE(g.triples.size() == 2);
  CHECK(g.triples[0].subject.value == "http://e/#a");
  CHECK(g.triples[0].object.value == "http://e/#b");
  CHECK(g.triples[0].line == 3);
  CHECK(g.triples[1].object.is_literal());
  CHECK(g.triples[1].object.datatype == "http://www.w3.org/2001/XMLSchema#float");
  CHECK(g.triples[1].line == 4);
}

TEST_CASE("Turtle: an undeclared prefix is an error with file and line") {
  try {
    (void)read_turtle(ezs_test::data("unknown_prefix.ttl"));
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          ezs_test::data("unknown_prefix.ttl") + ":5: error: not valid Turtle: undeclared prefix in 'rdfs:subClassOf'");
  }
}

TEST_CASE("Turtle: a syntax error names the line") {
  try {
    (void)read_turtle_text("@prefix ex: <http://e/#> .\nex:a ex:p .\n", "bad.ttl");
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(e.where().file == "bad.ttl");
    CHECK(e.where().line == 2);
  }
}

TEST_CASE("Turtle: binary data is refused") {
  const std::string text("@prefix ex: <http://e/#> .\n\0\x01\x02", 30);
  CHECK_THROWS_WITH_AS((void)read_turtle_text(text, "bin.ttl"),
                       "bin.ttl:2: error: not Turtle: the file contains a NUL byte (binary data?)", InputError);
}

TEST_CASE("a surrogate escape (\\uD800) is refused: it would put bytes that are not UTF-8 into headers") {
  CHECK_THROWS_WITH_AS((void)read_turtle_text("@prefix e: <http://e/#> .\ne:a e:p \"x\\uD800y\" .\n", "sur.ttl"),
                       "sur.ttl:2: error: not valid Turtle: a term that is not well-formed UTF-8 (a surrogate escape "
                       "such as \\uD800, or invalid bytes)",
                       InputError);
  CHECK(read_turtle_text("@prefix e: <http://e/#> .\ne:a e:p \"x\\u00E9\\U0001F600y\" .\n", "ok.ttl").triples.size() ==
        1);
}

TEST_CASE("first_invalid_utf8: overlong forms, surrogates, truncation and values past U+10FFFF") {
  CHECK(first_invalid_utf8("plain ascii") == std::string_view::npos);
  CHECK(first_invalid_utf8("caf\xC3\xA9 \xF0\x9F\x98\x80") == std::string_view::npos);
  CHECK(first_invalid_utf8("a\xC0\xAF") == 1);         // overlong '/'
  CHECK(first_invalid_utf8("ab\xED\xA0\x80") == 2);    // U+D800
  CHECK(first_invalid_utf8("\xE2\x82") == 0);          // truncated
  CHECK(first_invalid_utf8("\xF4\x90\x80\x80") == 0);  // U+110000
  CHECK(first_invalid_utf8("\xE0\x80\xAF") == 0);      // overlong 3-byte
  CHECK(first_invalid_utf8("x\x80") == 1);             // a lone continuation byte
}
