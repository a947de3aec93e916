#include "ezskiros/codegen/header_writer.hpp"

#include <doctest/doctest.h>

#include "../test_support.hpp"
#include "ezskiros/ontology/ontology_builder.hpp"
#include "ezskiros/ontology/rdf_xml_reader.hpp"
#include "ezskiros/ontology/turtle_reader.hpp"

using namespace ezs::codegen;
using namespace ezs::ontology;

namespace {
std::string generate(const std::vector<RdfGraph>& graphs, HeaderOptions opt = {}) {
  Diagnostics diag;
  const OntologyModel m = build_model(graphs, diag);
  return write_header(m, assign_cpp_names(m), opt, diag);
}
bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}
}  // namespace

TEST_CASE("classes become structs with IRI and CURIE, virtual bases only where a diamond needs them") {
  const std::string h = generate({read_rdf_xml(ezs_test::data("base.owl"))});
  // MultiTool reaches Thing1 through Gadget and through Tool: those two edges are virtual (one Thing1), its own
  // edges to Gadget and Tool are not (it is the only class below them).
  CHECK(contains(h,
                 "struct MultiTool : ::base::Gadget, ::base::Tool {\n"
                 "  static constexpr const char* iri = \"http://example.org/base.owl#MultiTool\";\n"
                 "  static constexpr const char* curie = \"base:MultiTool\";\n"
                 "  using ezs_set = ::ezs_gen_ontology::set;\n"
                 "  using ezs_parents = ::ezs::type_list<::base::Gadget, ::base::Tool>;\n};\n"));
  // One parent: the set is inherited, the parent named without a type_list. A root declares the set.
  CHECK(contains(h,
                 "/// A small device.\nstruct Gadget : virtual ::base::Thing1 {\n"
                 "  static constexpr const char* iri = \"http://example.org/base.owl#Gadget\";\n"
                 "  static constexpr const char* curie = \"base:Gadget\";\n"
                 "  using ezs_parents = ::base::Thing1;\n};\n"));
  CHECK(contains(h,
                 "struct Thing1 {\n"
                 "  static constexpr const char* iri = \"http://example.org/base.owl#Thing1\";\n"
                 "  static constexpr const char* curie = \"base:Thing1\";\n"
                 "  using ezs_set = ::ezs_gen_ontology::set;\n};\n"));
  CHECK(contains(h, "struct Tool : virtual ::base::Thing1 {"));
  // Parents are defined before children, so classes need no forward declarations; properties, which name their
  // inverses, have them.
  CHECK(!contains(h, "struct Thing1;\n"));
  CHECK(contains(h, "struct heldBy;\nstruct holds;\n"));
  CHECK(h.find("struct Thing1 {") < h.find("struct Gadget :"));
  CHECK(h.find("struct Gadget :") < h.find("struct MultiTool :"));
}

TEST_CASE("the classes with several parents are listed for the set: where classes that do not subsume meet") {
  const std::string h = generate({read_rdf_xml(ezs_test::data("base.owl"))});
  // A Gadget and a Tool can be one element, a MultiTool (ezs::elements_can_be_both).
  CHECK(contains(h,
                 "template <>\nstruct ezs::set_joins<::ezs_gen_ontology::set> {\n"
                 "  static constexpr const char* join0[] = {\"http://example.org/base.owl#MultiTool\", "
                 "\"http://example.org/base.owl#Gadget\", \"http://example.org/base.owl#Thing1\", "
                 "\"http://example.org/base.owl#Tool\"};\n"
                 "  static constexpr ::ezs::class_join items[] = {{join0, 4}};\n"
                 "  static constexpr ::ezs::class_joins all{items, 1};\n"
                 "  static constexpr const ::ezs::class_joins* table = &all;\n};\n"));
  CHECK(h.find("struct MultiTool :") < h.find("struct ezs::set_joins"));
  // An ontology without such a class leaves the primary template (no classes to look at).
  const std::string flat =
      generate({read_turtle_text("@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
                                 "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
                                 "<http://e.org/o#A> a owl:Class .\n"
                                 "<http://e.org/o#B> a owl:Class ; rdfs:subClassOf "
                                 "<http://e.org/o#A> .\n",
                                 "flat.ttl")});
  CHECK(contains(flat, "struct B : "));
  CHECK(!contains(flat, "set_joins"));
}

TEST_CASE("properties carry domain, range, super, inverse and functional traits") {
  const std::string h = generate({read_rdf_xml(ezs_test::data("base.owl"))});
  // The traits' defaults (no super-property, no inverse, not functional) are the base's, written only where they
  // differ; an object property declares the free-call constructor.
  CHECK(contains(h,
                 "struct holds : ::ezs::object_property {\n"
                 "  constexpr holds() = default;\n"
                 "  template <class ezs_Subject, class ezs_Object>\n"
                 "    requires ::ezs::valid_relation<holds, ezs_Subject, ezs_Object>\n"
                 "  constexpr holds(const ezs_Subject& ezs_subject, const ezs_Object& ezs_object, "
                 "::ezs::call_site ezs_at = {})\n"
                 "      : ::ezs::object_property(this, ezs_subject, ezs_object, ezs_at) {}\n"));
  CHECK(contains(h,
                 "  using domain = ::ezs::union_of<::base::Gadget, ::base::Place>;\n"
                 "  using range = ::base::Tool;\n"
                 "  using inverse = ::base::heldBy;\n};\n"));
  CHECK(contains(h,
                 "  using super = ::ezs::type_list<::base::holds>;\n  static constexpr bool functional = true;\n};\n"));
  CHECK(contains(h, "struct weight : ::ezs::data_property {\n  static constexpr const char* iri"));
  CHECK(contains(h, "  using range = ::ezs::xsd::float_;\n"));
  CHECK(contains(h, "struct label2 : ::ezs::data_property {"));
}

TEST_CASE("an equivalent class is an alias of its group's representative") {
  const std::string h = generate({read_rdf_xml(ezs_test::data("base.owl"))});
  CHECK(contains(h, "using Spot = ::base::Position;\n"));
  CHECK(contains(h, "struct Position : ::base::Place {"));
}

TEST_CASE("the member surface has one member per property") {
  const std::string h = generate({read_rdf_xml(ezs_test::data("base.owl"))});
  // Template and function parameters are spelled ezs_...: no ontology name can become one (cpp_identifier).
  CHECK(contains(h,
                 "  template <class ezs_Object>\n"
                 "    requires ::ezs::valid_relation<::base::holds, ezs_Self, ezs_Object>\n"
                 "  constexpr auto holds(const ezs_Object& ezs_object, ::ezs::call_site ezs_at = {}) const {\n"
                 "    return static_cast<const ezs_Self&>(*this).template ezs_relate<::base::holds>(ezs_object, "
                 "ezs_at);\n"));
  CHECK(contains(h,
                 "  template <class ezs_S = ezs_Self>\n    requires ::ezs::valid_data_subject<::base::weight, ezs_S>\n"
                 "  constexpr auto weight(::ezs::call_site ezs_at = {}) const {\n"));
}

TEST_CASE("same input, same bytes, the outer namespace wraps everything") {
  const auto graphs = std::vector<RdfGraph>{read_rdf_xml(ezs_test::data("base.owl"))};
  CHECK(generate(graphs) == generate(graphs));
  HeaderOptions opt;
  opt.outer_namespace = "lab";
  opt.set_name = "labset";
  const std::string h = generate(graphs, opt);
  CHECK(contains(h, "namespace lab {\n"));
  CHECK(contains(h, "struct Gadget : virtual ::lab::base::Thing1 {"));
  CHECK(contains(h, "  using ezs_set = ::lab::ezs_gen_labset::set;\n"));
}

TEST_CASE("the header records the fingerprint and the renamings") {
  Diagnostics diag;
  const OntologyModel m = build_model({read_turtle(ezs_test::data("names.ttl"))}, diag);
  const std::string h = write_header(m, assign_cpp_names(m), {}, diag);
  char fp[40];
  std::snprintf(fp, sizeof fp, "0x%016llxull", static_cast<unsigned long long>(m.fingerprint()));
  CHECK(contains(h, std::string("static constexpr std::uint64_t fingerprint = ") + fp + ";"));
  CHECK(contains(h, "// Renamed: property naming:operator is naming::operator_ (a C++ keyword)\n"));
}
