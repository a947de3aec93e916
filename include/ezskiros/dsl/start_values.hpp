// Compound skills whose tree is built when they start, from their own parameters' values: SkiROS2's
// `_expand_on_start = True` with an `expand(skill)` that reads `self.params` (one child per value of a
// multi-valued parameter, a child's value computed from the parent's, a shape that depends on a flag).
// Written `ezs::any_tree expand(const ezs::StartValues& v) const`. The launcher traces it at launch with
// stand-in values, once per value of every flag it reads, and checks each trace with the tree rules; when the
// skill starts, the tree is built with the real values, checked with the same rules, and run
// (docs/skiros2-idioms.md#trees-built-at-start, docs/launch-checks.md#trees-built-at-start).
#pragma once

#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <ezskiros/dsl/launch_tree.hpp>

namespace ezs {

/// The values of a compound skill's own parameters when it starts, read by parameter (`v[Names]`): what its
/// `expand(const StartValues&)` may read. Each value is text, as the skill manager holds it.
///
/// At launch the same expand() is traced with stand-ins: a parameter that has no default reads as empty,
/// `each` as one value, `number` as 1, and each `flag` as true in one trace and false in another. The real
/// tree is checked again when the skill starts (a count or a value the trace could not know).
class StartValues {
 public:
  /// `values[i]` is the value of `skill`'s parameter i (empty: not given). `traced`: a launch trace, in which
  /// the flags in `fixed` read as given and any other flag as its default (or false), and is logged.
  /// `max_each`: the most values `each` returns; more throw std::length_error (a value from a task file or a
  /// sibling's output must not make a tree of millions of children; the launcher passes its limit).
  StartValues(const skill_info& skill, std::vector<std::string> values, bool traced = false,
              std::map<std::string, bool> fixed = {}, std::size_t max_each = 100000)
      : skill_(&skill), values_(std::move(values)), traced_(traced), fixed_(std::move(fixed)), max_each_(max_each) {
    values_.resize(skill.param_count);
  }

  /// The value of parameter `p`, as text.
  template <class P>
  requires requires(const P& q) { q.ezs_index; }
  [[nodiscard]] const std::string& operator[](const P& p) const {
    return values_.at(static_cast<std::size_t>(p.ezs_index));
  }
  /// The values of a multi-valued parameter (SkiROS2's `params["Names"].values`): the value split at spaces
  /// and commas, empty parts dropped. A launch trace sees one stand-in value where none is given.
  template <class P>
  requires requires(const P& q) { q.ezs_index; }
  [[nodiscard]] std::vector<std::string> each(const P& p) const {
    std::vector<std::string> out = split((*this)[p], max_each_);
    if (out.size() > max_each_)
      throw std::length_error("parameter '" + std::string(name(p)) + "' has more than " + std::to_string(max_each_) +
                              " values (docs/hardening.md, \"Limits\")");
    if (out.empty() && traced_) out.push_back("<" + std::string(name(p)) + ">");
    return out;
  }
  /// `text` split at spaces and commas, empty parts dropped: what `each` reads. It stops after `most` + 1
  /// parts, so that a caller can tell there were more than `most`.
  [[nodiscard]] static std::vector<std::string> split(std::string_view text, std::size_t most = 100000) {
    std::vector<std::string> out;
    std::string part;
    for (char ch : text) {
      if (ch == ' ' || ch == ',' || ch == '\t' || ch == '\n') {
        if (!part.empty()) out.push_back(std::move(part));
        part.clear();
        if (out.size() > most) return out;
      } else {
        part += ch;
      }
    }
    if (!part.empty()) out.push_back(std::move(part));
    return out;
  }
  /// The elements a multi-valued parameter names (SkiROS2's `params["Objects"].values` of an Element
  /// parameter), as values of class C for specify<>: checked at compile time against the child parameter's
  /// class, and each, when the skill starts, against the world model (it exists and is a C there).
  template <class C, class P>
  requires(param_type_of<C>() == param_type::element) && requires(const P& q) { q.ezs_index; }
  [[nodiscard]] std::vector<configured<C>> elements(const P& p) const {
    if (traced_) element_reads_->push_back({p.ezs_index, &class_node_of<C>});
    std::vector<configured<C>> out;
    for (std::string& id : each(p)) out.push_back({{}, kept_->emplace_back(std::move(id))});
    return out;
  }
  /// The value of `p` as a number. Not a number: throws std::invalid_argument naming the parameter (the
  /// skill fails to start, with that message). A launch trace reads 1 where no value is given.
  template <class P>
  requires requires(const P& q) { q.ezs_index; }
  [[nodiscard]] double number(const P& p) const {
    const std::string& text = (*this)[p];
    if (text.empty() && traced_) return 1.0;
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(x))
      throw std::invalid_argument("parameter '" + std::string(name(p)) + "' is \"" + text + "\", not a finite number");
    return x;
  }
  /// Whether `p` (an xsd:boolean) is true. A launch trace branches here: the tree is traced with each value.
  template <class P>
  requires requires(const P& q) { q.ezs_index; }
  [[nodiscard]] bool flag(const P& p) const {
    const std::string key(name(p));
    if (traced_) {
      flags_read_->push_back(key);
      if (auto it = fixed_.find(key); it != fixed_.end()) return it->second;
    }
    const std::string& text = (*this)[p];
    return text == "true" || text == "1";
  }

  /// The flags read so far, in order (launch traces).
  [[nodiscard]] const std::vector<std::string>& flags_read() const { return *flags_read_; }
  /// A parameter read as a list of elements, and the class each must have.
  struct element_read {
    int param = -1;
    const class_node* cls = nullptr;
  };
  /// The parameters read with `elements` (launch traces): the launch check holds a task's values of them.
  [[nodiscard]] const std::vector<element_read>& element_reads() const { return *element_reads_; }
  [[nodiscard]] bool traced() const { return traced_; }

 private:
  const skill_info* skill_;
  std::vector<std::string> values_;
  bool traced_;
  std::map<std::string, bool> fixed_;
  std::size_t max_each_;
  std::shared_ptr<std::deque<std::string>> kept_ = std::make_shared<std::deque<std::string>>();  // elements' ids
  std::shared_ptr<std::vector<std::string>> flags_read_ = std::make_shared<std::vector<std::string>>();

  std::shared_ptr<std::vector<element_read>> element_reads_ = std::make_shared<std::vector<element_read>>();

  template <class P>
  std::string_view name(const P& p) const {
    return skill_->params[p.ezs_index].name;
  }
};

/// The tree of S built from the values its parameters have when it starts. Empty unless S builds its tree at
/// start.
template <skill_description S>
any_tree start_tree_of(const StartValues& v) {
  if constexpr (start_compound<S>) {
    S skill;
    return skill.expand(v);
  } else {
    return {};
  }
}

}  // namespace ezs
