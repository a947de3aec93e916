// Compound skills whose tree depends on launch configuration: `ezs::any_tree expand(const ezs::LaunchConfig&)`.
// Include this header to write one; the launcher builds each such tree once at launch, checks it
// (tree_report.hpp) and runs that same tree (docs/architecture.md#running-skills).
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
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
    keep_strings(0, 0);
  }
  /// A processor of `kind` over `children`, which may be any number (a tree built at start: one child per
  /// value). `at` is where it is written, for a retry count's diagnostic.
  any_tree(node_kind kind, std::vector<any_tree> children, int retries = 0, source_line at = no_source_line) {
    node_record root{};
    root.kind = kind;
    root.retries = retries;
    root.at = at;
    nodes.push_back(root);
    int previous = -1;
    for (const any_tree& c : children) {
      if (c.nodes.empty()) continue;
      const int offset = static_cast<int>(nodes.size());
      const int binding_offset = static_cast<int>(bindings.size());
      for (node_record r : c.nodes) {
        r.first_binding += binding_offset;
        if (r.first_child >= 0) r.first_child += offset;
        if (r.next_sibling >= 0) r.next_sibling += offset;
        nodes.push_back(r);
      }
      bindings.insert(bindings.end(), c.bindings.begin(), c.bindings.end());
      if (previous >= 0)
        nodes[static_cast<std::size_t>(previous)].next_sibling = offset;
      else
        nodes[0].first_child = offset;
      previous = offset;
    }
    // The children's strings live in their own stores: this tree keeps copies.
    keep_strings(0, 0);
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

  void keep_strings(std::size_t first_node, std::size_t first_binding) {
    for (std::size_t i = first_node; i < nodes.size(); ++i) nodes[i].at.file = keep_file(nodes[i].at.file);
    for (std::size_t i = first_binding; i < bindings.size(); ++i) {
      binding_record& b = bindings[i];
      b.child_param = keep(b.child_param);
      b.element = keep(b.element);
      b.config_key = keep(b.config_key);
      b.value.text = keep(b.value.text);
      b.at.file = keep_file(b.at.file);
    }
  }
};

// Processors over children known only at run time, for trees built at start (start_values.hpp):
// `ezs::parallel_ff(children)` with `std::vector<ezs::any_tree> children`.
#define EZS_ANY_PROCESSOR_(fn, kind)                       \
  inline any_tree fn(std::vector<any_tree> children) {     \
    return any_tree(node_kind::kind, std::move(children)); \
  }
EZS_ANY_PROCESSOR_(sequence, sequence)
EZS_ANY_PROCESSOR_(sequence_star, sequence_star)
EZS_ANY_PROCESSOR_(selector, selector)
EZS_ANY_PROCESSOR_(selector_star, selector_star)
EZS_ANY_PROCESSOR_(parallel_ff, parallel_ff)
EZS_ANY_PROCESSOR_(parallel_fs, parallel_fs)
#undef EZS_ANY_PROCESSOR_

}  // namespace ezs
