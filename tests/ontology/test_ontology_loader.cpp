#include "ezskiros/ontology/ontology_builder.hpp"
#include "ezskiros/ontology/ontology_loader.hpp"

#include <doctest/doctest.h>

#include "../test_support.hpp"

using namespace ezs::ontology;

TEST_CASE("owl:imports is resolved on the search path, and an import cycle terminates") {
  Diagnostics diag;
  LoadOptions opt;
  opt.files = {ezs_test::data("importer.owl")};
  opt.search_path = {ezs_test::data("search")};
  const auto graphs = load_graphs(opt, diag);
  REQUIRE(graphs.size() == 2);  // imported.owl imports importer.owl back: loaded once
  CHECK(graphs[1].file == ezs_test::data("search") + "/imported.owl");
  const OntologyModel m = build_model(graphs, diag);
  CHECK(m.is_subclass("http://example.org/importer.owl#Widget", "http://example.org/imported.owl#Part"));
  CHECK(diag.warnings().empty());
}

TEST_CASE("an import that is neither given nor on the search path is an error at the import's line") {
  Diagnostics diag;
  LoadOptions opt;
  opt.files = {ezs_test::data("missing_import.owl")};
  opt.search_path = {ezs_test::data("search")};
  CHECK_THROWS_WITH_AS((void)load_graphs(opt, diag),
                       (ezs_test::data("missing_import.owl") +
                        ":5: error: owl:imports <http://example.org/nowhere.owl> not found: no file given or on the "
                        "search path declares that ontology and no 'nowhere.owl' (bare or with a known extension) is "
                        "on the search path (" +
                        ezs_test::data("search") + "); pass the file or add its directory with --search-path")
                           .c_str(),
                       InputError);
}

TEST_CASE("the same file given twice is read once") {
  Diagnostics diag;
  LoadOptions opt;
  opt.files = {ezs_test::data("base.owl"), ezs_test::data("base.owl")};
  CHECK(load_graphs(opt, diag).size() == 1);
}

TEST_CASE("syntax is chosen by extension, or by content for other names") {
  ezs_test::TempDir dir("syntax");
  dir.write("onto.data", "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n<http://e/#A> a owl:Class .\n");
  const RdfGraph g = read_rdf_file(dir.file("onto.data"));
  REQUIRE(g.triples.size() == 1);
  CHECK(g.triples[0].subject.value == "http://e/#A");
}
