// Reading run records: what the viewer and the plots rely on is checked, and a bad record is refused with its
// file and line.
#include <doctest/doctest.h>

#include "ezskiros/ontology/diagnostics.hpp"
#include "record_file.hpp"
#include "record_fixture.hpp"

using ezs::viewer::line_of;
using ezs::viewer::read_record;
using nlohmann::json;

namespace {
std::string refusal(const std::string& name, const std::string& text) {
  const std::string path = ezs_test::write_file(name, text);
  try {
    read_record(path);
  } catch (const ezs::ontology::InputError& e) {
    return std::string(e.what()).substr(path.size());  // ":LINE: error: ..."
  }
  return "accepted";
}
}  // namespace

TEST_CASE("a well-formed record is read as is") {
  const std::string text = ezs_test::minimal_record();
  const auto r = read_record(ezs_test::write_file("good.json", text));
  CHECK(r.text == text);
  CHECK(r.json["samples"].size() == 2);
  CHECK(r.json["samples"][1]["held"] == "http://x/a#Cup-1");
}

TEST_CASE("line_of finds where a value starts, through objects, arrays and keys with slashes") {
  const std::string text = ezs_test::minimal_record();
  CHECK(line_of(text, json::json_pointer("/format")) == 2);
  CHECK(line_of(text, json::json_pointer("/scene/links/0/shapes/0/pose")) == 8);
  CHECK(line_of(text, json::json_pointer("/scene/joints/0/upper")) == 11);
  CHECK(line_of(text, json::json_pointer("/samples/1/links")) == 22);
  CHECK(line_of(text, json::json_pointer("/samples/1/objects/http:~1~1x~1a#Cup-1")) == 21);
  CHECK(line_of(text, json::json_pointer("/samples/7")) == 0);
  CHECK(line_of("{\"a\\\"b\": {\n\"c\": [1,\n{\"d\": 2}]}}", json::json_pointer("/a\"b/c/1/d")) == 3);  // escaped key
  CHECK(line_of("{\"a\": [\"x]\", \"y\\\"]\",\n3]}", json::json_pointer("/a/2")) == 2);  // brackets inside strings
}

TEST_CASE("bad records are refused with file, line and what is wrong") {
  CHECK(refusal("missing.json", "") ==
        ":1: error: not JSON: syntax error while parsing value - unexpected end of input; "
        "expected '[', '{', or a literal");
  CHECK(refusal("syntax.json", "{\n\"format\": \"ezskiros-record/2\",\n\"seed\": ,\n}") ==
        ":3: error: not JSON: syntax error while parsing value - unexpected ','; expected '[', '{', or a literal");
  std::string v1 = ezs_test::minimal_record();
  v1.replace(v1.find("ezskiros-record/2"), 17, "ezskiros-record/1");
  CHECK(refusal("v1.json", v1) ==
        ":2: error: /format: record format \"ezskiros-record/1\": this ezskiros reads "
        "ezskiros-record/2 (record the run again with `ezskiros run --record`)");
  CHECK(refusal("links.json", ezs_test::minimal_record("[]")) ==
        ":22: error: /samples/1/links: sample has 0 link poses, the scene has 1 links");
  CHECK(refusal("pose.json", ezs_test::minimal_record("[[0,0,0]]")) ==
        ":22: error: /samples/1/links/0: a pose is [x, y, z, qx, qy, qz, qw] (7 numbers)");
  CHECK(refusal("shape.json", ezs_test::minimal_record("[[0,0,0,0,0,0,1]]", "cone")) ==
        ":7: error: /scene/links/0/shapes/0/type: unknown shape type \"cone\" (box, cylinder, sphere or mesh)");
  CHECK(refusal("no_mesh.json", ezs_test::minimal_record("[[0,0,0,0,0,0,1]]", "mesh")) ==
        ":7: error: /scene/links/0/shapes/0: missing \"mesh\"");
  std::string late = ezs_test::minimal_record();
  late.replace(late.find("{\"t\": 0.1,"), 10, "{\"t\": -1,");
  CHECK(refusal("order.json", late) == ":20: error: /samples/1/t: time -1 is before the previous entry's");
  std::string no_outcome = ezs_test::minimal_record();
  no_outcome.erase(no_outcome.find("\"outcome\": \"success\",\n"), 22);
  CHECK(refusal("outcome.json", no_outcome) == ":1: error: missing \"outcome\"");
  CHECK(refusal("array.json", "[1, 2]") ==
        ":1: error: not a run record (expected a JSON object with \"format\": "
        "\"ezskiros-record/2\")");
}

TEST_CASE("a record refused at launch has a report and no samples, and is readable") {
  const auto r = read_record(ezs_test::write_file(
      "refused.json",
      "{\"format\": \"ezskiros-record/2\", \"seed\": 1, \"outcome\": \"refused at launch\", \"scene\": null,\n"
      "\"report\": {\"errors\": 1, \"warnings\": 0, \"problems\": []}, \"events\": [], \"messages\": [],\n"
      "\"trajectories\": [], \"world_changes\": [], \"samples\": []}"));
  CHECK(r.json["scene"].is_null());
}

namespace {
/// The minimal record whose link is drawn as mesh `index` of the scene's `meshes` (a JSON array, on line 11).
std::string with_mesh(const std::string& meshes, const std::string& index) {
  std::string r = ezs_test::minimal_record();
  r.replace(r.find("\"type\": \"box\""), 13, "\"type\": \"mesh\", \"mesh\": " + index);
  r.replace(r.find("  \"joints\": ["), 13, "  \"meshes\": " + meshes + ", \"joints\": [");
  return r;
}
}  // namespace

TEST_CASE("a link drawn as a mesh: the record's meshes are checked before the page draws them") {
  const std::string tetrahedron =
      "[{\"vertices\": [0,0,0, 1,0,0, 0,1,0, 0,0,1], \"triangles\": [0,2,1, 0,1,3, 0,3,2, 1,2,3]}]";
  const auto r = read_record(ezs_test::write_file("mesh.json", with_mesh(tetrahedron, "0")));
  CHECK(r.json["scene"]["meshes"][0]["triangles"].size() == 12);
  CHECK(refusal("mesh_index.json", with_mesh(tetrahedron, "1")) ==
        ":7: error: /scene/links/0/shapes/0/mesh: not the index of one of the scene's 1 meshes");
  CHECK(refusal("mesh_negative.json", with_mesh(tetrahedron, "-1")) ==
        ":7: error: /scene/links/0/shapes/0/mesh: not the index of one of the scene's 1 meshes");
  CHECK(
      refusal("vertex_index.json", with_mesh("[{\"vertices\": [0,0,0, 1,0,0, 0,1,0], \"triangles\": [0,1,3]}]", "0")) ==
      ":11: error: /scene/meshes/0/triangles/2: not the index of one of the 3 vertices");
  CHECK(refusal("vertices.json", with_mesh("[{\"vertices\": [0,0,0, 1,0], \"triangles\": []}]", "0")) ==
        ":11: error: /scene/meshes/0/vertices: x y z per vertex: 5 numbers");
  CHECK(refusal("triangles.json", with_mesh("[{\"vertices\": [0,0,0], \"triangles\": [0,0]}]", "0")) ==
        ":11: error: /scene/meshes/0/triangles: three vertex indices per triangle: 2 indices");
  CHECK(refusal("vertex_type.json", with_mesh("[{\"vertices\": [0,0,\"x\"], \"triangles\": []}]", "0")) ==
        ":11: error: /scene/meshes/0/vertices/2: expected a number, found \"x\"");
}
