#include "ezskiros/runtime/config_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <map>
#include <vector>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/input_file.hpp"
#include "ezskiros/ontology/limits.hpp"

namespace ezs::runtime {

namespace {

/// Keys are names a skill reads (`stow.location`): nothing else can be meant, and nothing else reaches a message.
bool is_key(const std::string& k) {
  if (k.empty() || k.size() > 256) return false;
  for (const char c : k)
    if (!(std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.' || c == '/'))
      return false;
  return true;
}

class ConfigReader {
 public:
  ConfigReader(const std::string& name, LaunchConfig& config) : name_(name), config_(config) {}

  void read(const std::string& text) {
    if (text.find('\0') != std::string::npos) fail(0, "holds a NUL byte; a configuration file is text");
    // One document: a second "---" (or a "..." end marker) is refused here, before parsing. yaml-cpp 0.7's
    // LoadAll never returns on some inputs (",h": found by the config fuzz target), its Load does.
    int line = 1;
    bool started = false;
    for (std::size_t at = 0; at < text.size(); ++line) {
      const std::size_t end = std::min(text.find('\n', at), text.size());
      const std::string_view l(text.data() + at, end - at);
      const bool marker = (l.rfind("---", 0) == 0 || l.rfind("...", 0) == 0) &&
                          (l.size() == 3 || l[3] == ' ' || l[3] == '\t' || l[3] == '\r');
      if (marker && (started || l[0] == '.')) fail(line, "holds more than one YAML document; give one mapping");
      started |= marker || (!l.empty() && l.find_first_not_of(" \t\r") != std::string_view::npos && l[0] != '#');
      at = end + 1;
    }
    YAML::Node doc;
    try {
      doc = YAML::Load(text);
    } catch (const YAML::Exception& e) {  // ParserException, DeepRecursion: both carry the line
      fail(e.mark.line + 1, "is not YAML: " + e.msg);
    }
    if (!doc || doc.IsNull()) return;  // an empty file: no values
    if (!doc.IsMap()) fail(doc.Mark().line + 1, "must be a mapping of keys to values (key: value)");
    mapping(doc, "", 1);
  }

 private:
  const std::string& name_;
  LaunchConfig& config_;
  std::map<std::string, int> lines_;  // key -> the line it was given at
  std::size_t nodes_ = 0;

  static constexpr int kMaxDepth = 16;
  static constexpr std::size_t kMaxNodes = 10000;  // aliases can make a small file a large tree

  [[noreturn]] void fail(int line, const std::string& why) const {
    throw ontology::InputError({name_, line}, "configuration file " + why);
  }

  void mapping(const YAML::Node& map, const std::string& prefix, int depth) {
    if (depth > kMaxDepth) fail(map.Mark().line + 1, "nests mappings more than " + std::to_string(kMaxDepth) + " deep");
    for (const auto& kv : map) {
      if (++nodes_ > kMaxNodes)
        fail(kv.first.Mark().line + 1, "holds more than " + std::to_string(kMaxNodes) + " keys and values");
      const int line = kv.first.Mark().line + 1;
      if (!kv.first.IsScalar() || !is_key(kv.first.Scalar()))
        fail(line, "has a key that is not a name (letters, digits, _ - . /)");
      const std::string key = prefix + kv.first.Scalar();
      const YAML::Node& value = kv.second;
      if (value.IsMap()) {
        mapping(value, key + ".", depth + 1);
        continue;
      }
      if (value.IsNull()) fail(line, "gives '" + key + "' no value");
      if (!value.IsScalar()) fail(line, "gives '" + key + "' a list; values are single strings or numbers");
      if (const auto [it, fresh] = lines_.emplace(key, line); !fresh)
        fail(line, "gives '" + key + "' twice (first at line " + std::to_string(it->second) + ")");
      config_.set(key, value.Scalar(), {name_, line});
    }
  }
};

}  // namespace

void read_config_text(const std::string& text, const std::string& name, LaunchConfig& config) {
  ConfigReader(name, config).read(text);
}

void read_config_file(const std::string& path, LaunchConfig& config) {
  read_config_text(ontology::read_input_file(path, ontology::limits::config_bytes), path, config);
}

}  // namespace ezs::runtime
