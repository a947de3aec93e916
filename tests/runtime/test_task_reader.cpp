#include <doctest/doctest.h>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/runtime/task.hpp"

using namespace ezs::runtime;

TEST_CASE("a task file: processors, skills, arguments and parameters, with lines") {
  const Task t = read_task_text(R"(<task name="tidy">
  <param name="Cup" type="skiros:Product" value="skiros:Product-9"/>
  <sequence>
    <skill type="pick" Object="$Cup"/>
    <retry_on_fail n="2">
      <skill type="place" PlacingLocation="skiros:TableSpot-7"/>
    </retry_on_fail>
  </sequence>
</task>)",
                                "tidy.xml");
  CHECK(t.name == "tidy");
  REQUIRE(t.params.size() == 1);
  CHECK(t.params[0].line == 2);
  CHECK(t.root.kind == ezs::node_kind::sequence);
  REQUIRE(t.root.children.size() == 2);
  CHECK(t.root.children[0].skill == "pick");
  CHECK(t.root.children[0].args[0].name == "Object");
  CHECK(t.root.children[0].args[0].value == "$Cup");
  CHECK(t.root.children[0].line == 4);
  CHECK(t.root.children[1].kind == ezs::node_kind::retry_on_fail);
  CHECK(t.root.children[1].retries == 2);
  CHECK(t.root.children[1].children[0].line == 6);
}

TEST_CASE("bad task files: an error with file and line, never a crash") {
  auto error = [](const std::string& text) {
    try {
      (void)read_task_text(text, "t.xml");
    } catch (const ezs::ontology::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(error("<task name=\"t\"><sequence>") ==
        "t.xml:1: error: not well-formed XML: Premature end of data in tag sequence line 1");
  CHECK(error("<task name=\"t\">\n  <loop/>\n</task>") ==
        "t.xml:2: error: unknown element <loop>; expected <skill> or a processor (sequence, sequence_star, selector, "
        "selector_star, parallel_ff, parallel_fs, retry_on_fail, no_fail)");
  CHECK(error("<task name=\"t\">\n  <skill Object=\"x\"/>\n</task>") ==
        "t.xml:2: error: <skill> needs a type attribute (the skill's name)");
  CHECK(error("<task>\n<skill type=\"a\"/></task>") == "t.xml:1: error: <task> needs a name attribute");
  CHECK(error("<task name=\"t\"><retry_on_fail n=\"x\"><skill type=\"a\"/></retry_on_fail></task>") ==
        "t.xml:1: error: <retry_on_fail> needs n=\"<0..1000>\" [docs/troubleshooting.md#retry-count]");
  for (const char* n : {"-1", "1001", "99999999999999999999"})
    CHECK(error(std::string("<task name=\"t\">\n<retry_on_fail n=\"") + n +
                "\"><skill type=\"a\"/></retry_on_fail></task>") ==
          "t.xml:2: error: <retry_on_fail> needs n=\"<0..1000>\" [docs/troubleshooting.md#retry-count]");
  CHECK(error(std::string("\x00\x01\x02binary", 9)).rfind("t.xml:1: error: not well-formed XML", 0) == 0);
  CHECK(error("<plan/>") == "t.xml:1: error: the root element is <plan>, not <task>");
  std::string deep = "<task name=\"t\">";
  for (int i = 0; i < 100; ++i) deep += "<sequence>";
  deep += "<skill type=\"a\"/>";
  for (int i = 0; i < 100; ++i) deep += "</sequence>";
  CHECK(error(deep + "</task>") == "t.xml:1: error: the tree is nested more than 64 levels deep");
}

TEST_CASE("lines past 65,535 are the lines written (libxml2 keeps 16 bits of a line in its nodes)") {
  // The same task after 10 and after 70,010 comment lines: every node 70,000 lines later, as written.
  const auto task_after = [](int comment_lines) {
    std::string text = "<task name=\"t\">\n";
    for (int i = 0; i < comment_lines; ++i) text += "<!-- a comment -->\n";
    return text +
           "<sequence>\n  <skill type=\"a\"/>\n  <skill type=\"b\"\n    Object=\"x\"/><skill type=\"c\"/>\n"
           "  <sequence><skill type=\"d\"/></sequence>\n</sequence>\n</task>\n";
  };
  const Task near = read_task_text(task_after(10), "t.xml");
  const Task far = read_task_text(task_after(70010), "t.xml");
  CHECK(near.root.line == 12);
  CHECK(far.root.line == 70012);
  REQUIRE(far.root.children.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) CHECK(far.root.children[i].line == near.root.children[i].line + 70000);
  CHECK(far.root.children[0].line == 70013);
  CHECK(far.root.children[3].children[0].line == near.root.children[3].children[0].line + 70000);
  try {
    std::string bad = task_after(70010);
    bad.replace(bad.find("<skill type=\"c\"/>"), 17, "<loop/>");
    (void)read_task_text(bad, "t.xml");
    FAIL("no error");
  } catch (const ezs::ontology::InputError& e) {
    CHECK(std::string(e.what()).rfind("t.xml:70015: error: unknown element <loop>", 0) == 0);
  }
}
