#include "ezskiros/codegen/generate.hpp"
#include "ezskiros/ontology/diagnostics.hpp"

#include <doctest/doctest.h>

#include <sstream>

#include "../command_runner.hpp"
#include "../test_support.hpp"
#include "ezskiros/app/gen_command.hpp"

using namespace ezs::codegen;
using namespace ezs::ontology;

namespace {
ezs_test::CommandRun gen(const std::vector<std::string>& args) {
  return ezs_test::run_command(ezs::app::gen_command(), args);
}
}  // namespace

TEST_CASE("gen writes NAME.hpp and prints each renaming") {
  ezs_test::TempDir dir("gen_ok");
  const ezs_test::CommandRun r =
      gen({"--owl", ezs_test::data("names.ttl"), "--out", dir.path.string(), "--name", "naming"});
  CHECK(r.code == 0);
  CHECK(std::filesystem::exists(dir.file("naming.hpp")));
  CHECK(r.err.find("ezskiros gen: renamed property naming:operator is naming::operator_ (a C++ keyword)\n") !=
        std::string::npos);
}

TEST_CASE("gen output is byte-identical across runs") {
  ezs_test::TempDir a("gen_a"), b("gen_b");
  for (auto* d : {&a, &b})
    REQUIRE(gen({"--owl", ezs_test::data("base.owl"), ezs_test::data("typing_extra.ttl"), "--out", d->path.string(),
                 "--name", "x", "--quiet"})
                .code == 0);
  CHECK(ezs_test::slurp(a.file("x.hpp")) == ezs_test::slurp(b.file("x.hpp")));
}

TEST_CASE("unusable input: exit 2, the error on stderr, and the previous header untouched") {
  ezs_test::TempDir dir("gen_bad");
  dir.write("x.hpp", "// previous\n");
  for (const char* bad : {"malformed.owl", "cycle.ttl", "unknown_prefix.ttl", "missing_import.owl"}) {
    CAPTURE(bad);
    const ezs_test::CommandRun r = gen({"--owl", ezs_test::data(bad), "--out", dir.path.string(), "--name", "x"});
    CHECK(r.code == 2);
    CHECK(r.err.find(ezs_test::data(bad) + ":") == 0);
    CHECK(r.err.find(": error: ") != std::string::npos);
    CHECK(ezs_test::slurp(dir.file("x.hpp")) == "// previous\n");
    CHECK(ezs_test::temporaries_of(dir.file("x.hpp")).empty());
  }
}

TEST_CASE("a missing input file: exit 2, naming it") {
  ezs_test::TempDir dir("gen_missing");
  const ezs_test::CommandRun r = gen({"--owl", "/nonexistent/a.owl", "--out", dir.path.string()});
  CHECK(r.code == 2);
  CHECK(r.err == "/nonexistent/a.owl: error: cannot open file: no such file\n");
}

TEST_CASE("an undeclared class in a domain: a warning naming it, and the header is written") {
  ezs_test::TempDir dir("gen_warn");
  const ezs_test::CommandRun r =
      gen({"--owl", ezs_test::data("undeclared_domain.ttl"), "--out", dir.path.string(), "--name", "u"});
  CHECK(r.code == 0);
  CHECK(r.err.find("warning: <http://example.org/undeclared.owl#Ghost> is the domain of undeclared:p") !=
        std::string::npos);
  CHECK(ezs_test::slurp(dir.file("u.hpp")).find("struct Ghost {") != std::string::npos);
}

TEST_CASE("usage errors exit 64 (the table in docs/commands.md), naming the problem and where help is") {
  CHECK(gen({"--owl"}).code == ezs::app::exit_code::usage);
  const auto bogus = gen({"--bogus"});
  CHECK(bogus.code == ezs::app::exit_code::usage);
  CHECK(bogus.err.find("ezskiros gen: ") == 0);
  CHECK(bogus.err.ends_with("Run 'ezskiros gen --help' for its options.\n"));
  const auto ns = gen({"--owl", "a.owl", "--out", "d", "--namespace", "not valid"});
  CHECK(ns.code == ezs::app::exit_code::usage);
  CHECK(ns.err ==
        "ezskiros gen: --namespace 'not valid' is not a C++ identifier\n"
        "Run 'ezskiros gen --help' for its options.\n");
  const auto help = gen({"--help"});
  CHECK(help.code == 0);
  CHECK(help.out.find("--owl") != std::string::npos);
}
