// Compound skills whose tree depends on launch configuration: `ezs::any_tree expand(const ezs::LaunchConfig&)`.
// Include this header to write one; the launcher builds each such tree once at launch, checks it
// (tree_report.hpp) and runs that same tree (docs/architecture.md#running-skills).
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <ezskiros/dsl/launch_config.hpp>
#include <ezskiros/dsl/tree.hpp>

namespace ezs {

// ---- trees that depend on launch configuration -----------------------------------------------------------
/// A tree of any size, at run time: what `expand(const LaunchConfig&)` returns, since its shape depends on
/// values the compiler does not have. It owns every string its records name (values from the configuration,
/// element ids, file names), so it can outlive the values it was built from.
struct any_tree {
  std::vector<node_record> nodes;
  std::vector<binding_record> bindings;

  any_tree() = default;
  template <std::size_t N, std::size_t B>
  any_tree(const tree<N, B>& t)  // NOLINT(google-explicit-constructor): any tree converts
      : nodes(t.nodes, t.nodes + N), bindings(t.bindings, t.bindings + B) {
    for (auto& n : nodes) n.at.file = keep_file(n.at.file);
    for (auto& b : bindings) {
      b.child_param = keep(b.child_param);
      b.element = keep(b.element);
      b.config_key = keep(b.config_key);
      b.value.text = keep(b.value.text);
      b.at.file = keep_file(b.at.file);
    }
  }
  [[nodiscard]] tree_view view() const { return {nodes.data(), nodes.size(), bindings.data(), bindings.size()}; }

  /// A copy of `s` that lives as long as this tree (and its copies): what its records may point at.
  std::string_view keep(std::string_view s) {
    if (s.empty()) return {};
    return strings_->emplace_back(s);
  }
  const char* keep_file(const char* f) { return f == nullptr ? nullptr : strings_->emplace_back(f).c_str(); }

 private:
  std::shared_ptr<std::deque<std::string>> strings_ = std::make_shared<std::deque<std::string>>();
};

}  // namespace ezs
