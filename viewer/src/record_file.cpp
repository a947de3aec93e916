#include "record_file.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/input_file.hpp"
#include "ezskiros/ontology/limits.hpp"

namespace ezs::viewer {

using nlohmann::json;

namespace {

constexpr const char* kFormat = "ezskiros-record/2";

// A scanner over well-formed JSON that stops where a pointer leads: nlohmann's parser keeps no positions.
struct Scanner {
  const std::string& s;
  std::size_t at = 0;
  int line = 1;

  void skip_space() {
    while (at < s.size() && (s[at] == ' ' || s[at] == '\t' || s[at] == '\n' || s[at] == '\r')) {
      if (s[at] == '\n') ++line;
      ++at;
    }
  }
  std::string string_token() {  // at the opening quote; returns the contents, \" \\ \/ unescaped (others kept)
    std::string out;
    for (++at; at < s.size() && s[at] != '"'; ++at) {
      if (s[at] == '\\' && at + 1 < s.size()) {
        const char next = s[++at];
        if (next != '"' && next != '\\' && next != '/') out += '\\';
      }
      out += s[at];
    }
    ++at;
    return out;
  }
  void skip_value() {
    skip_space();
    if (at >= s.size()) return;
    if (s[at] == '"') {
      string_token();
    } else if (s[at] == '{' || s[at] == '[') {
      const char close = s[at] == '{' ? '}' : ']';
      ++at;
      skip_space();
      if (at < s.size() && s[at] == close) {
        ++at;
        return;
      }
      while (at < s.size()) {
        if (close == '}') {
          skip_space();
          string_token();
          skip_space();
          ++at;  // ':'
        }
        skip_value();
        skip_space();
        if (at < s.size() && s[at++] == close) return;
      }
    } else {
      while (at < s.size() && std::string_view(",]} \t\r\n").find(s[at]) == std::string_view::npos) ++at;
    }
  }
  // Descends into the value at the cursor along tokens[depth...]; false if a token is absent.
  bool descend(const std::vector<std::string>& tokens, std::size_t depth) {
    skip_space();
    if (depth == tokens.size()) return true;
    if (at >= s.size() || (s[at] != '{' && s[at] != '[')) return false;
    const bool object = s[at] == '{';
    ++at;
    for (std::size_t index = 0;; ++index) {
      skip_space();
      if (at >= s.size() || s[at] == '}' || s[at] == ']') return false;
      std::string key = std::to_string(index);
      if (object) {
        key = string_token();
        skip_space();
        ++at;  // ':'
      }
      if (key == tokens[depth]) return descend(tokens, depth + 1);
      skip_value();
      skip_space();
      if (at < s.size() && s[at] == ',') ++at;
    }
  }
};

std::vector<std::string> tokens_of(const json::json_pointer& p) {
  std::vector<std::string> out;
  for (json::json_pointer q = p; !q.empty(); q.pop_back()) out.insert(out.begin(), q.back());
  return out;
}

// Checks the fields the viewer and the plots read; the first problem is thrown with the line it is on.
class Checker {
 public:
  explicit Checker(const RecordFile& r) : r_(r) {}

  void run() {
    const json& j = r_.json;
    if (!j.is_object())
      fail(json::json_pointer(),
           "not a run record (expected a JSON object with \"format\": \"" + std::string(kFormat) + "\")");
    const json::json_pointer root;
    need(root / "format", json::value_t::string);
    if (j["format"] != kFormat)
      fail(root / "format", "record format " + j["format"].dump() + ": this ezskiros reads " + kFormat +
                                " (record the run again with `ezskiros run --record`)");
    need(root / "outcome", json::value_t::string);
    if (j.contains("tree")) {  // the whole tree, before it ran (optional: records of refused runs have none)
      need(root / "tree", json::value_t::array);
      for (std::size_t i = 0; i < j["tree"].size(); ++i) {
        const json::json_pointer n = root / "tree" / i;
        if (!j[n].is_object()) fail(n, "expected an object");
        need(n / "node", json::value_t::string);
        need(n / "parent", json::value_t::string);
      }
    }
    timed(root / "events", {{"node", json::value_t::string}, {"state", json::value_t::string}});
    timed(root / "messages", {{"text", json::value_t::string}});
    timed(root / "world_changes", {{"change", json::value_t::string}});
    timed(root / "trajectories", {{"duration", json::value_t::number_float},
                                  {"planning_ms", json::value_t::number_float},
                                  {"tcp_path", json::value_t::array}});
    for (std::size_t i = 0; i < j["trajectories"].size(); ++i) {
      const json::json_pointer p = root / "trajectories" / i;
      if (j[p].contains("node")) need(p / "node", json::value_t::string);
      for (std::size_t k = 0; k < j[p]["tcp_path"].size(); ++k) {
        const json& point = j[p]["tcp_path"][k];
        if (!point.is_array() || point.size() != 3 || !std::all_of(point.begin(), point.end(), is_number))
          fail(p / "tcp_path" / k, "a tool path point is [x, y, z] (3 numbers)");
      }
    }
    timed(root / "samples", {{"joints", json::value_t::array},
                             {"gripper", json::value_t::number_float},
                             {"held", json::value_t::string},
                             {"objects", json::value_t::object},
                             {"links", json::value_t::array}});
    if (!j.contains("scene") || j["scene"].is_null()) {
      if (!j["samples"].empty()) fail(root / "samples", "samples without a \"scene\" to place them in");
      return;
    }
    scene(root / "scene");
    const std::size_t links = j["scene"]["links"].size();
    const std::size_t joints = j["scene"]["joints"].size();
    for (std::size_t i = 0; i < j["samples"].size(); ++i) {
      const json::json_pointer s = root / "samples" / i;
      if (j[s]["links"].size() != links)
        fail(s / "links", "sample has " + std::to_string(j[s]["links"].size()) + " link poses, the scene has " +
                              std::to_string(links) + " links");
      if (j[s]["joints"].size() != joints)
        fail(s / "joints", "sample has " + std::to_string(j[s]["joints"].size()) + " joint positions, the scene has " +
                               std::to_string(joints) + " joints");
      numbers(s / "joints");
      for (std::size_t k = 0; k < links; ++k) pose(s / "links" / k);
      for (const auto& [id, p] : j[s]["objects"].items()) pose(s / "objects" / id);
    }
  }

 private:
  const RecordFile& r_;

  [[noreturn]] void fail(const json::json_pointer& at, const std::string& message) const {
    const int line = at.empty() ? 1 : line_of(r_.text, at);
    throw ontology::InputError({r_.path, line}, (at.empty() ? "" : at.to_string() + ": ") + message);
  }
  static const char* type_name(json::value_t t) {
    switch (t) {
      case json::value_t::string:
        return "a string";
      case json::value_t::array:
        return "an array";
      case json::value_t::object:
        return "an object";
      case json::value_t::boolean:
        return "true or false";
      default:
        return "a number";
    }
  }
  static bool has_type(const json& v, json::value_t t) {
    if (t == json::value_t::number_float) return v.is_number();
    return v.type() == t;
  }
  // Every access below goes through need() or present() first: a const json's operator[] on a missing key or
  // pointer is undefined behaviour (found by fuzz_record: a shape without "pose").
  void present(const json::json_pointer& at) const {
    if (!r_.json.contains(at)) fail(at.parent_pointer(), "missing \"" + at.back() + "\"");
  }
  void need(const json::json_pointer& at, json::value_t t) const {
    present(at);
    if (!has_type(r_.json[at], t))
      fail(at, std::string("expected ") + type_name(t) + ", found " + r_.json[at].dump(-1).substr(0, 40));
  }
  // An array of objects with a number "t" in non-decreasing order, and the given fields.
  void timed(const json::json_pointer& at, std::initializer_list<std::pair<const char*, json::value_t>> fields) const {
    need(at, json::value_t::array);
    double last = -1e300;
    for (std::size_t i = 0; i < r_.json[at].size(); ++i) {
      const json::json_pointer e = at / i;
      if (!r_.json[e].is_object()) fail(e, "expected an object");
      need(e / "t", json::value_t::number_float);
      const double t = r_.json[e]["t"].get<double>();
      if (t < last) fail(e / "t", "time " + r_.json[e]["t"].dump() + " is before the previous entry's");
      last = t;
      for (const auto& [name, type] : fields) need(e / name, type);
    }
  }
  static bool is_number(const json& x) { return x.is_number(); }
  void numbers(const json::json_pointer& at) const {
    const json& a = r_.json[at];
    for (std::size_t k = 0; k < a.size(); ++k)
      if (!a[k].is_number()) fail(at / k, "expected a number, found " + a[k].dump(-1).substr(0, 40));
  }
  void pose(const json::json_pointer& at) const {
    present(at);
    const json& p = r_.json[at];
    if (!p.is_array() || p.size() != 7 || !std::all_of(p.begin(), p.end(), is_number))
      fail(at, "a pose is [x, y, z, qx, qy, qz, qw] (7 numbers)");
  }
  // A mesh the shapes draw: a multiple of 3 numbers, and triangles of vertex indices that are there.
  void mesh(const json::json_pointer& at) const {
    need(at, json::value_t::object);
    need(at / "vertices", json::value_t::array);
    need(at / "triangles", json::value_t::array);
    numbers(at / "vertices");
    const std::size_t vertices = r_.json[at]["vertices"].size();
    if (vertices % 3 != 0) fail(at / "vertices", "x y z per vertex: " + std::to_string(vertices) + " numbers");
    const json& triangles = r_.json[at]["triangles"];
    if (triangles.size() % 3 != 0)
      fail(at / "triangles", "three vertex indices per triangle: " + std::to_string(triangles.size()) + " indices");
    for (std::size_t k = 0; k < triangles.size(); ++k)
      if (!triangles[k].is_number_unsigned() || triangles[k].get<std::uint64_t>() >= vertices / 3)
        fail(at / "triangles" / k, "not the index of one of the " + std::to_string(vertices / 3) + " vertices");
  }
  void shape(const json::json_pointer& at, std::size_t meshes) const {
    need(at, json::value_t::object);
    need(at / "type", json::value_t::string);
    const std::string type = r_.json[at]["type"];
    if (type == "box") {
      need(at / "size", json::value_t::array);
    } else if (type == "cylinder") {
      need(at / "radius", json::value_t::number_float);
      need(at / "length", json::value_t::number_float);
    } else if (type == "sphere") {
      need(at / "radius", json::value_t::number_float);
    } else if (type == "mesh") {
      present(at / "mesh");
      const json& m = r_.json[at]["mesh"];
      if (!m.is_number_unsigned() || m.get<std::uint64_t>() >= meshes)
        fail(at / "mesh", "not the index of one of the scene's " + std::to_string(meshes) + " meshes");
    } else {
      fail(at / "type", "unknown shape type \"" + type + "\" (box, cylinder, sphere or mesh)");
    }
    pose(at / "pose");
  }
  void scene(const json::json_pointer& at) const {
    need(at, json::value_t::object);
    need(at / "links", json::value_t::array);
    need(at / "objects", json::value_t::array);
    need(at / "joints", json::value_t::array);
    // Records before meshes were drawn have none.
    std::size_t meshes = 0;
    if (r_.json[at].contains("meshes")) {
      need(at / "meshes", json::value_t::array);
      meshes = r_.json[at]["meshes"].size();
      for (std::size_t i = 0; i < meshes; ++i) mesh(at / "meshes" / i);
    }
    for (std::size_t i = 0; i < r_.json[at]["links"].size(); ++i) {
      const json::json_pointer l = at / "links" / i;
      need(l / "name", json::value_t::string);
      need(l / "shapes", json::value_t::array);
      for (std::size_t k = 0; k < r_.json[l]["shapes"].size(); ++k) shape(l / "shapes" / k, meshes);
    }
    for (std::size_t i = 0; i < r_.json[at]["objects"].size(); ++i) {
      const json::json_pointer o = at / "objects" / i;
      need(o / "id", json::value_t::string);
      need(o / "label", json::value_t::string);
      shape(o / "shape", meshes);
    }
    for (std::size_t i = 0; i < r_.json[at]["joints"].size(); ++i) {
      const json::json_pointer q = at / "joints" / i;
      need(q / "name", json::value_t::string);
      need(q / "lower", json::value_t::number_float);
      need(q / "upper", json::value_t::number_float);
    }
  }
};

}  // namespace

int line_of(const std::string& text, const json::json_pointer& pointer) {
  Scanner scanner{text};
  return scanner.descend(tokens_of(pointer), 0) ? scanner.line : 0;
}

namespace {

/// A record is a few levels deep (samples / objects / pose): deeper JSON is no record, and the scanner
/// above and json::dump() recurse per level, so it is refused before either runs.
constexpr int kMaxJsonDepth = ontology::limits::json_nesting;

void check_depth(const std::string& text, const std::string& path) {
  int depth = 0, line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
    } else if (c == '"') {
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\') ++i;
      }
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        throw ontology::InputError({path, line}, "not a run record: JSON nested more than " +
                                                     std::to_string(kMaxJsonDepth) +
                                                     " deep (docs/hardening.md, \"Limits\")");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

int line_of_offset(const std::string& text, std::size_t offset) {
  const std::size_t upto = std::min(offset, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(upto), '\n'));
}

}  // namespace

RecordFile read_record(const std::string& path) {
  return parse_record(ontology::read_input_file(path, ontology::limits::record_bytes), path);
}

RecordFile parse_record(std::string text, const std::string& path) {
  RecordFile r;
  r.path = path;
  r.text = std::move(text);
  if (r.text.size() > ontology::limits::record_bytes)
    throw ontology::InputError({path, 0}, "a record of " + std::to_string(r.text.size()) + " bytes; " +
                                              ontology::limits::limit_text(ontology::limits::record_bytes));
  check_depth(r.text, path);
  try {
    r.json = json::parse(r.text);
  } catch (const json::out_of_range& e) {
    // A number JSON can write but a double cannot hold (1e400): nlohmann names the token, not its place.
    std::string what = e.what();
    int line = 0;
    if (const auto q = what.find("parsing '"); q != std::string::npos) {
      const std::string token = what.substr(q + 9, what.find('\'', q + 9) - (q + 9));
      if (const auto at = r.text.find(token); at != std::string::npos) line = line_of_offset(r.text, at);
      what = "number " + token + " is out of range";
    }
    throw ontology::InputError({path, line}, "not a run record: " + what);
  } catch (const json::parse_error& e) {
    const int line = line_of_offset(r.text, e.byte);
    std::string what = e.what();
    // nlohmann's text: "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error ... ; <detail>"
    if (const auto colon = what.find(": ", what.find("parse error")); colon != std::string::npos)
      what = what.substr(colon + 2);
    throw ontology::InputError({path, line}, "not JSON: " + what);
  }
  Checker(r).run();
  return r;
}

}  // namespace ezs::viewer
