// Compound skills whose tree depends on launch configuration: `ezs::any_tree expand(const ezs::LaunchConfig&)`.
// Include this header to write one; the launcher traces them at launch (tree_report.hpp).
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <ezskiros/dsl/tree.hpp>

namespace ezs {

// ---- trees that depend on launch configuration -----------------------------------------------------------
/// Launch configuration values (key, value), as strings: what `expand(const ezs::LaunchConfig&)` reads.
class LaunchConfig {
 public:
  LaunchConfig() = default;
  LaunchConfig(std::initializer_list<std::pair<std::string, std::string>> values) : values_(values) {}
  void set(std::string key, std::string value) { values_.emplace_back(std::move(key), std::move(value)); }
  /// The value of `key`, or `fallback`.
  [[nodiscard]] std::string get(std::string_view key, std::string_view fallback = {}) const {
    for (auto it = values_.rbegin(); it != values_.rend(); ++it)
      if (it->first == key) return it->second;
    return std::string(fallback);
  }

 private:
  std::vector<std::pair<std::string, std::string>> values_;
};

/// A tree of any size, at run time: what `expand(const LaunchConfig&)` returns, since its shape depends on
/// values the compiler does not have.
struct any_tree {
  std::vector<node_record> nodes;
  std::vector<binding_record> bindings;

  any_tree() = default;
  template <std::size_t N, std::size_t B>
  any_tree(const tree<N, B>& t)  // NOLINT(google-explicit-constructor): any tree converts
      : nodes(t.nodes, t.nodes + N), bindings(t.bindings, t.bindings + B) {}
  [[nodiscard]] tree_view view() const { return {nodes.data(), nodes.size(), bindings.data(), bindings.size()}; }
};

}  // namespace ezs
