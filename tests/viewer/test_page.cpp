// The replay page and the commands: what the record puts into the page cannot break out of its element, the
// page references nothing outside itself, and the commands write their files or refuse with file and line.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../command_runner.hpp"
#include "ezskiros/app/view_commands.hpp"
#include "ezskiros/viewer/view_command.hpp"
#include "html_page.hpp"
#include "plots.hpp"
#include "record_file.hpp"
#include "record_fixture.hpp"

using namespace ezs::viewer;

namespace {
std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST_CASE("the record goes into the page with every '<' escaped, and the title is HTML-escaped too") {
  const std::string record = R"({"format": "ezskiros-record/2", "outcome": "failure: </script><!-- <b>"})";
  const std::string page = render_page(record, "a <b> & \"c\"");
  CHECK(count(page, R"({"format": "ezskiros-record/2", "outcome": "failure: \u003c/script>\u003c!-- \u003cb>"})") == 1);
  CHECK(count(page, "<title>a &lt;b&gt; &amp; &quot;c&quot;</title>") == 1);
  CHECK(count(page, "@EZS_") == 0);
  CHECK(count(page, "</script>") == 2);  // the record's element and the script's: nothing in between closed one
  CHECK(count(page, "<script id=\"ezs-record\" type=\"application/json\">") == 1);
}

TEST_CASE("the page needs no network: no external scripts, styles, images or fonts") {
  const std::string page = render_page("{}", "t");
  CHECK(count(page, "<script src") == 0);
  CHECK(count(page, "<link") == 0);
  CHECK(count(page, "@import") == 0);
  CHECK(count(page, "url(http") == 0);
  CHECK(page.size() > 300000);  // three.js is inside
}

TEST_CASE("default page path: .json becomes .html, anything else gets .html appended") {
  CHECK(default_html_path("build/demo-record.json") == "build/demo-record.html");
  CHECK(default_html_path("run.rec") == "run.rec.html");
  CHECK(default_html_path(".json") == ".json.html");
}

TEST_CASE("ezskiros view writes the page, and a bad record exits 2 naming file and line and writes nothing") {
  const std::string record = ezs_test::write_file("view.json", ezs_test::minimal_record());
  const std::string html = std::string(EZS_VIEWER_TEST_DIR) + "/view-out.html";
  std::filesystem::remove(html);
  const auto ok = ezs_test::run_command(ezs::app::view_command(), {record, "--out", html});
  CHECK(ok.code == 0);
  CHECK(ok.out == "viewer written to " + html + " (open it in a browser; it needs no network)\n");
  CHECK(count(slurp(html), "\"format\": \"ezskiros-record/2\"") == 1);
  // A page named with a line break: written, and said on one line.
  const std::string broken = std::string(EZS_VIEWER_TEST_DIR) + "/view\nerror: out.html";
  const auto said = ezs_test::run_command(ezs::app::view_command(), {record, "--out", broken});
  CHECK(said.out == "viewer written to " + std::string(EZS_VIEWER_TEST_DIR) +
                        "/view<U+000A>error: out.html (open it in a browser; it needs no network)\n");
  std::filesystem::remove(broken);
  for (const auto& e : std::filesystem::directory_iterator(EZS_VIEWER_TEST_DIR))  // no temporary left beside it
    CHECK(e.path().filename().string().rfind(".view-out.html.tmp-", 0) != 0);

  const std::string bad = ezs_test::write_file("view-bad.json", ezs_test::minimal_record("[]"));
  const std::string bad_html = std::string(EZS_VIEWER_TEST_DIR) + "/view-bad.html";
  std::filesystem::remove(bad_html);
  const auto refused = ezs_test::run_command(ezs::app::view_command(), {bad});
  CHECK(refused.code == ezs::app::exit_code::unusable_input);
  CHECK(refused.err == bad + ":22: error: /samples/1/links: sample has 0 link poses, the scene has 1 links\n");
  CHECK_FALSE(std::filesystem::exists(bad_html));

  const auto usage = ezs_test::run_command(ezs::app::view_command(), {});
  CHECK(usage.code == ezs::app::exit_code::usage);
  CHECK(usage.err == "ezskiros view: RECORD is required\nRun 'ezskiros view --help' for its options.\n");
}

TEST_CASE("the plot script draws every joint with its limits, the held interval, and each plan by its node") {
  const RecordFile r = read_record(ezs_test::write_file("plot.json", ezs_test::minimal_record()));
  const std::string g = plot_script(r, "out/plot-joints.png", "out/plot-planning.png");
  CHECK(count(g, "$joints << EOD\n0 0.5\n0.1 0.6\nEOD\n") == 1);
  CHECK(count(g, "set title 'j1'\nset yrange [-3.48:3.48]\n") == 1);
  CHECK(count(g,
              "plot $joints using 1:2 with lines lw 2 lc rgb '#1f4fbf', -3 with lines dt 2 lc rgb '#d7263d', 3 with") ==
        1);
  CHECK(count(g, "set object rect from 0.1, graph 0 to 0.1, graph 1") == 1);  // held from the second sample to the end
  CHECK(count(g, "$plans << EOD\n0 1.5 1\nEOD\n") == 1);
  CHECK(count(g, "set xtics ('pick@4/move_arm#2' 0)\n") == 1);
  CHECK(count(g, "set output 'out/plot-joints.png'") == 1);
  CHECK(count(g, "set output 'out/plot-planning.png'") == 1);
}
