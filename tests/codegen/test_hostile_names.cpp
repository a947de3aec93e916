// Hostile names reaching generated C++: whatever an ontology, a file name or --name holds, the header either
// is refused or compiles under both compilers with -Werror and defines no macro (docs/hardening.md,
// "Generated headers"). The property test draws random Unicode for every IRI part, comment and file name.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "../command_runner.hpp"
#include "../test_support.hpp"
#include "ezskiros/app/gen_command.hpp"
#include "ezskiros/codegen/cpp_names.hpp"
#include "ezskiros/codegen/cpp_text.hpp"

using namespace ezs::codegen;
using namespace ezs::ontology;

namespace {

int gen(const std::vector<std::string>& args, std::string* err_text = nullptr) {
  const ezs_test::CommandRun r = ezs_test::run_command(ezs::app::gen_command(), args);
  if (err_text != nullptr) *err_text = r.err;
  return r.code;
}

/// Runs `command` (paths made by the test only), its output into `log`; true when it exited 0.
bool shell(const std::string& command, const std::string& log) {
  return std::system((command + " > '" + log + "' 2>&1").c_str()) == 0;
}

std::set<std::string> macro_names(const std::string& compiler, const std::string& tu, const std::string& dir) {
  const std::string out = dir + "/macros.txt";
  REQUIRE(shell(compiler + " -std=c++20 -dM -E -I" + EZS_INCLUDE_DIR + " -I" + dir + " '" + tu + "'", out));
  std::set<std::string> names;
  std::istringstream in(ezs_test::slurp(out));
  for (std::string define, name; in >> define >> name;) {
    names.insert(name.substr(0, name.find('(')));
    std::string rest;
    std::getline(in, rest);
  }
  return names;
}

/// The headers in `dir` compile with every warning an error (g++ also -Wbidi-chars=any), and including
/// them defines no macro that the plain includes do not.
void check_headers_compile(const std::string& dir, const std::vector<std::string>& headers) {
  std::ostringstream tu;
  tu << "#include <cstdint>\n#include <string_view>\n#include <ezskiros/ezskiros.hpp>\n";
  for (const auto& h : headers) tu << "#include \"" << h << "\"\n";
  tu << "int main() { return 0; }\n";
  const std::string with = dir + "/with.cpp", without = dir + "/without.cpp";
  std::ofstream(with) << tu.str();
  std::ofstream(without) << "#include <cstdint>\n#include <string_view>\n#include <ezskiros/ezskiros.hpp>\n";
  for (const std::string& compiler : {std::string(EZS_TEST_GXX), std::string(EZS_TEST_CLANGXX)}) {
    if (compiler.empty()) continue;
    CAPTURE(compiler);
    const bool gnu = compiler.find("clang") == std::string::npos;
    const std::string log = dir + "/compile.log";
    const bool ok =
        shell(compiler + " -std=c++20 -fsyntax-only -Wall -Wextra -Wpedantic -Werror" +
                  (gnu ? " -Wbidi-chars=any" : "") + " -I" + EZS_INCLUDE_DIR + " -I" + dir + " '" + with + "'",
              log);
    if (!ok) FAIL_CHECK(ezs_test::slurp(log).substr(0, 4000));
    CHECK(macro_names(compiler, with, dir) == macro_names(compiler, without, dir));
  }
}

/// A Turtle IRI holding any code point but a space (Turtle refuses that one even escaped): every character
/// as a \U escape.
std::string turtle_iri(const std::u32string& text) {
  std::string out = "<";
  char buf[16];
  for (char32_t c : text) {
    if (c == U' ') c = U'_';
    std::snprintf(buf, sizeof buf, "\\U%08X", static_cast<unsigned>(c));
    out += buf;
  }
  return out + ">";
}
std::string turtle_string(const std::u32string& text) {
  std::string out = "\"";
  char buf[16];
  for (const char32_t c : text) {
    std::snprintf(buf, sizeof buf, "\\U%08X", static_cast<unsigned>(c));
    out += buf;
  }
  return out + "\"";
}
std::u32string ascii(const std::string& s) {
  return {s.begin(), s.end()};
}

std::string utf8(const std::u32string& text) {
  std::string out;
  for (const char32_t c : text) {
    if (c < 0x80) {
      out += static_cast<char>(c);
    } else if (c < 0x800) {
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
      out += static_cast<char>(0xE0 | (c >> 12));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (c >> 18));
      out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    }
  }
  return out;
}

/// Random text drawn mostly from what breaks C++ lexing: line breaks, backslashes, form feeds, quotes,
/// digraph and directive spellings, bidi controls, BOMs, non-ASCII letters, and C++ names that mean
/// something already (the names the issue found).
std::u32string random_text(std::mt19937& rng, std::size_t max_len) {
  static const std::vector<std::u32string> pieces = {
      U"\n",      U"\r",        U"\f",         U"\v",   U"\\",   U"\"",         U"'",      U"?",
      U"?\?/",    U"%:define ", U"#define ",   U"*/",   U"/*",   U"//",         U"\u202E", U"\u2066",
      U"\u200F",  U"\uFEFF",    U"\u2028",     U"é",    U"中",   U"\U0001F916", U"range",  U"domain",
      U"inverse", U"super",     U"functional", U"iri",  U"Self", U"S",          U"size_t", U"main",
      U"linux",   U"unix",      U"typeof",     U"ezs_", U"__",   U"_Z",         U"std",    U"NULL",
      U" ",       U"#",         U"/",          U":",    U"-",    U"0",          U"class",  U"x"};
  std::uniform_int_distribution<std::size_t> len(1, max_len), pick(0, pieces.size() - 1), ch(0x20, 0x2FFF);
  std::u32string out;
  for (std::size_t n = len(rng), i = 0; i < n; ++i) {
    if (rng() % 3 == 0) {
      char32_t c = static_cast<char32_t>(ch(rng));
      if (c >= 0xD800 && c <= 0xDFFF) c = U'x';
      out += c;
    } else {
      out += pieces[pick(rng)];
    }
  }
  return out;
}

}  // namespace

TEST_CASE("a string literal holds exactly the bytes, and nothing in it can end it or form a trigraph") {
  CHECK(cpp_string_literal("skiros:Product") == "\"skiros:Product\"");
  CHECK(cpp_string_literal("a\"b\\c") == "\"a\\\"b\\\\c\"");
  CHECK(cpp_string_literal("line\nnext") == "\"line\\012next\"");
  CHECK(cpp_string_literal("?\?/") == "\"\\?\\?/\"");
  CHECK(cpp_string_literal("\xc3\xa9"
                           "1") == "\"\\303\\2511\"");  // three digits: the '1' stays a '1'
  CHECK(cpp_string_literal(std::string("\0", 1)) == "\"\\000\"");
}

TEST_CASE("comment text cannot end its line, splice the next one, or carry control or bidi characters") {
  CHECK(cpp_comment_text("A small device.") == "A small device.");
  CHECK(cpp_comment_text("x\n%:define private public") == "x %:define private public");
  CHECK(cpp_comment_text("ends in a backslash\\\f") == "ends in a backslash<U+005C><U+000C>");
  CHECK(cpp_comment_text("?\?/") == "?<U+003F>/");
  CHECK(cpp_comment_text("caf\xc3\xa9 \xe2\x80\xae"
                         "evil") == "caf\xc3\xa9 <U+202E>evil");
  CHECK(cpp_comment_text("bad \xed\xa0\x80 utf8 \xff") == "bad <0xED><0xA0><0x80> utf8 <0xFF>");
  CHECK(cpp_comment_text("trailing   ") == "trailing");
}

TEST_CASE("identifiers never collide with the generated code, the library, macros or global names") {
  for (const char* name : {"range", "domain", "inverse", "super", "functional", "iri", "curie", "linux", "unix",
                           "typeof", "NULL", "std", "subject", "INT8_MAX"})
    CHECK(cpp_identifier(name) == std::string(name) + "_");
  CHECK(cpp_identifier("ezs") == "xezs_");
  CHECK(cpp_identifier("ezs_set") == "xezs_set");
  CHECK(cpp_identifier("report_contradiction") == "xreport_contradiction");
  CHECK(cpp_identifier("size_t") == "size_t");  // inside a namespace it is harmless
  CHECK(cpp_namespace_name("size_t") == "size_t_");
  CHECK(cpp_namespace_name("main") == "main_");
  CHECK(cpp_namespace_name("_1abc") == "x_1abc");
}

TEST_CASE("the issue's injections: the header compiles, defines nothing, and shows the text escaped") {
  ezs_test::TempDir dir("hostile_known");
  const std::string owl = "http://example.org/evil.owl#";
  std::ostringstream ttl;
  ttl << "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
      << "<http://example.org/evil.owl> a owl:Ontology .\n"
      // A newline in an IRI, then a digraph directive: once it ended the // comment it was written into.
      << turtle_iri(ascii(owl + "A\n%:define\n%:error injected")) << " a owl:Class ;\n"
      << "  rdfs:comment " << turtle_string(ascii("ends in a backslash\\\f")) << " .\n";
  for (const char* name : {"range", "domain", "inverse", "super", "functional", "iri", "Self", "S", "size_t", "linux",
                           "unix", "typeof", "object_property", "ezs_set", "call_site", "file", "line"}) {
    ttl << "<" << owl << name << "> a owl:ObjectProperty ; rdfs:domain <" << owl << "Thing> .\n";
    ttl << "<" << owl << "C" << name << "> a owl:Class ; rdfs:subClassOf <" << owl << "Thing> .\n";
  }
  // Two members that become one name after renaming: evil:links and other:links, and a third one already
  // spelled like the renamed member.
  ttl << "<" << owl << "links> a owl:ObjectProperty .\n<http://example.org/other.owl#links> a owl:ObjectProperty .\n"
      << "<" << owl << "other_links> a owl:ObjectProperty .\n"
      << "<" << owl
      << "B\xe2\x80\xae"
         "dir> a owl:Class .\n";
  // `main` and `size_t` as namespaces (prefixes derived from the ontology IRI's last segment).
  ttl << "<http://example.org/main#M> a owl:Class .\n<http://example.org/size_t#N> a owl:Class .\n";
  dir.write("evil.ttl", ttl.str());
  // The same attack in RDF/XML, spelled as the review found it: a character reference for the newline.
  dir.write("evil2.owl",
            "<?xml version=\"1.0\"?>\n<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\"\n"
            "         xmlns:owl=\"http://www.w3.org/2002/07/owl#\">\n"
            "  <owl:Ontology rdf:about=\"http://example.org/evil2.owl\"/>\n"
            "  <owl:Class rdf:about=\"http://example.org/evil2.owl#X&#10;%:define private public\"/>\n"
            "</rdf:RDF>\n");
  std::string err;
  const int code = gen(
      {"--owl", dir.file("evil.ttl"), dir.file("evil2.owl"), "--out", dir.path.string(), "--name", "evil", "--quiet"},
      &err);
  INFO(err);
  REQUIRE(code == 0);
  const std::string header = ezs_test::slurp(dir.file("evil.hpp"));
  // The directives are still there, but inside comments and string literals: no line of the header starts one.
  CHECK(header.find("\n%:") == std::string::npos);
  CHECK(header.find("\"http://example.org/evil.owl#A\\012%:define\\012%:error_injected\"") != std::string::npos);
  CHECK(header.find("\"http://example.org/evil2.owl#X\\012%:define private public\"") != std::string::npos);
  CHECK(header.find("/// ends in a backslash<U+005C><U+000C>\n") != std::string::npos);
  check_headers_compile(dir.path.string(), {"evil.hpp", "evil_digest.hpp"});
}

TEST_CASE("property: random Unicode in every IRI part, comment, file name and --name compiles or is refused") {
  const char* seed_env = std::getenv("EZS_PROPERTY_SEED");
  const unsigned seed = seed_env != nullptr ? static_cast<unsigned>(std::strtoul(seed_env, nullptr, 10)) : 20261215u;
  std::mt19937 rng(seed);
  CAPTURE(seed);
  ezs_test::TempDir dir("hostile_random");
  std::vector<std::string> headers;
  int refused_names = 0;
  const int cases = 12;
  for (int i = 0; i < cases; ++i) {
    const std::u32string ns = U"http://example.org/" + random_text(rng, 6) + U"#";
    auto iri = [&] { return turtle_iri(ns + random_text(rng, 8)); };
    const std::string a = iri(), b = iri(), p = iri(), d = iri();
    std::ostringstream ttl;
    ttl << "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
        << "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
        << turtle_iri(U"http://example.org/" + random_text(rng, 6)) << " a owl:Ontology .\n"
        << a << " a owl:Class ; rdfs:subClassOf " << b << " ; rdfs:comment " << turtle_string(random_text(rng, 12))
        << " .\n"
        << b << " a owl:Class ; rdfs:label " << turtle_string(random_text(rng, 6)) << " .\n"
        << p << " a owl:ObjectProperty ; rdfs:domain " << a << " ; rdfs:range " << b << " ; rdfs:comment "
        << turtle_string(random_text(rng, 12)) << " .\n"
        << d << " a owl:DatatypeProperty ; rdfs:domain " << b << " .\n";
    // The input file's own name is random too (it is shown in the banner); '/' cannot be in a file name.
    std::string file_name = utf8(random_text(rng, 6));
    for (char& c : file_name)
      if (c == '/' || c == '\0') c = '_';
    const std::string file = dir.file("in" + std::to_string(i) + file_name + ".ttl");
    std::ofstream(file, std::ios::binary) << ttl.str();
    // Every other case also draws a random --name: it is refused (exit 1) unless it is a plain name.
    std::string name = "case" + std::to_string(i);
    if (i % 2 == 1) name = utf8(random_text(rng, 4));
    std::string err;
    const int code = gen({"--owl", file, "--out", dir.path.string(), "--name", name, "--namespace",
                          "case" + std::to_string(i), "--quiet"},
                         &err);
    CAPTURE(err);
    if (code == ezs::app::exit_code::usage) {
      CHECK(err.find("ezskiros gen: --name '") == 0);
      ++refused_names;
      continue;
    }
    // The reader may refuse an IRI serd will not take (exit 2); anything it takes must compile.
    CHECK((code == 0 || code == 2));
    if (code == 2) MESSAGE(err);
    if (code == 0) headers.push_back(name + ".hpp");
  }
  const std::string summary = std::to_string(headers.size()) + " of " + std::to_string(cases) +
                              " random ontologies generated (" + std::to_string(refused_names) + " --name refused)";
  MESSAGE(summary);
  REQUIRE(headers.size() >= cases / 3);  // the test must exercise the writer, not only the reader
  std::vector<std::string> with_digests = headers;
  for (const auto& h : headers) with_digests.push_back(h.substr(0, h.size() - 4) + "_digest.hpp");
  check_headers_compile(dir.path.string(), with_digests);
}

TEST_CASE("--name is a name, never a path") {
  ezs_test::TempDir dir("hostile_name");
  for (const char* bad : {"../../x", "a/b", "", "..", "x y", "-x"}) {
    CAPTURE(bad);
    std::string err;
    CHECK(gen({"--owl", ezs_test::data("names.ttl"), "--out", dir.path.string(), "--name", bad}, &err) ==
          ezs::app::exit_code::usage);
    CHECK(err == std::string("ezskiros gen: --name '") + bad +
                     "' is not a name: use letters, digits, '_' and '-', starting with a letter or '_'\n"
                     "Run 'ezskiros gen --help' for its options.\n");
  }
  CHECK_FALSE(std::filesystem::exists(dir.path.parent_path().parent_path() / "x.hpp"));
}

TEST_CASE("a symlink planted at the output is replaced, never followed") {
  ezs_test::TempDir dir("hostile_symlink");
  dir.write("victim.txt", "precious\n");
  std::filesystem::create_symlink(dir.file("victim.txt"), dir.file("x.hpp"));
  // The old predictable temporary name, planted too.
  std::filesystem::create_symlink(dir.file("victim.txt"), dir.file("x.hpp.tmp"));
  REQUIRE(gen({"--owl", ezs_test::data("names.ttl"), "--out", dir.path.string(), "--name", "x", "--quiet"}) == 0);
  CHECK(ezs_test::slurp(dir.file("victim.txt")) == "precious\n");
  CHECK_FALSE(std::filesystem::is_symlink(dir.file("x.hpp")));
  CHECK(ezs_test::slurp(dir.file("x.hpp")).find("// Generated by ezskiros-gen") == 0);
  CHECK(ezs_test::temporaries_of(dir.file("x.hpp")).empty());
}

TEST_CASE("a digest beside a header of another ontology does not compile, and says why") {
  ezs_test::TempDir dir("hostile_pair");
  REQUIRE(gen({"--owl", ezs_test::data("names.ttl"), "--out", dir.path.string(), "--name", "x", "--quiet"}) == 0);
  const std::string digest = ezs_test::slurp(dir.file("x_digest.hpp"));
  REQUIRE(gen({"--owl", ezs_test::data("base.owl"), "--out", dir.path.string(), "--name", "x", "--quiet"}) == 0);
  std::ofstream(dir.file("x_digest.hpp")) << digest;  // as if killed between the two renames
  std::ofstream(dir.file("tu.cpp")) << "#include \"x_digest.hpp\"\nint main() {}\n";
  const std::string log = dir.file("log.txt");
  CHECK_FALSE(shell(std::string(EZS_TEST_GXX) + " -std=c++20 -fsyntax-only -I" + EZS_INCLUDE_DIR + " -I" +
                        dir.path.string() + " '" + dir.file("tu.cpp") + "'",
                    log));
  CHECK(ezs_test::slurp(log).find(
            "this digest and the header beside it come from different ontologies: regenerate them") !=
        std::string::npos);
}
