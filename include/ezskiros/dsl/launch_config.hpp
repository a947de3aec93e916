// The launch configuration a configured compound skill's `expand(const ezs::LaunchConfig&)` reads. Every read
// says what the value must be (an element of a class, a literal of a datatype and range, a term, one of a
// choice's alternatives) and is logged, so the launch check can solve those constraints against the
// configuration and the scene, and trace every alternative of a choice, before anything runs
// (docs/launch-checks.md#configured-values).
#pragma once

#include <cstdint>
#include <deque>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <ezskiros/dsl/param.hpp>

namespace ezs {

/// Where a configuration value was given: a line of a configuration file, or the command line (`file` empty).
struct config_origin {
  std::string file;
  int line = 0;
};

/// How an expand() read a configuration key.
enum class config_read : std::uint8_t {
  text,     // get(key): a string, unconstrained
  element,  // get<C>(key), C an ontology class: the id of an element of class C in the scene
  literal,  // get<D>(key), D an XSD datatype: a literal of D (within the bounds given)
  term,     // get<ezs::class_term>(key) or get<ezs::property_term>(key): a class or property of the ontology
  choice    // choice(key, {alternatives}): one of the alternatives; the launch check traces each one
};

/// What a typed read allows: a fallback when the key is not given (none: the key is required), and for
/// numbers, bounds (inclusive). `c.get<xsd::double_>("speed", {.fallback = "0.5", .min = 0.05, .max = 1.0})`.
struct config_spec {
  // Initialised, so that a designated initializer may leave any of them out without a warning (-Wextra).
  std::optional<std::string_view> fallback = std::nullopt;
  std::optional<double> min = std::nullopt;
  std::optional<double> max = std::nullopt;
};

/// One read of a configuration key: the constraint it puts on the value, and where expand() made it.
struct config_use {
  std::string key;
  config_read read = config_read::text;
  const class_node* type = nullptr;       // element: its class; literal: its datatype; term: class_term/property_term
  std::vector<std::string> alternatives;  // choice
  std::optional<std::string> fallback;
  std::optional<double> min, max;  // literal
  source_line at = no_source_line;
};

/// A configured value, as specify<> binds it to a child's parameter: the key it was read from and its text.
/// C is what the read declared (an ontology class, an XSD datatype, ezs::class_term or ezs::property_term);
/// `specify<"P">(c.get<C>(key))` is checked at compile time against P's type, and the value at launch.
template <parameter_type C>
struct configured {
  using ezs_configured = C;
  std::string_view key;
  std::string_view text;  // empty: not given and no fallback (reported at launch as config-missing)
};

/// Launch configuration values (key, value), as strings, with where each was given. A value a read returns
/// lives as long as the configuration: a tree may keep a view of it.
class LaunchConfig {
 public:
  struct entry {
    std::string key, value;
    config_origin from;
  };

  LaunchConfig() = default;
  LaunchConfig(std::initializer_list<std::pair<std::string, std::string>> values) {
    for (const auto& [k, v] : values) set(k, v);
  }
  /// Sets `key`; a later value of a key overrides an earlier one (a configuration file, then --config).
  void set(std::string key, std::string value, config_origin from = {}) {
    entries_.push_back({std::move(key), std::move(value), std::move(from)});
  }

  // ---- what expand() reads ----------------------------------------------------------------------------
  /// The value of `key`, or `fallback`: a string the launch check does not constrain.
  [[nodiscard]] const std::string& get(std::string_view key, std::string_view fallback = {},
                                       const char* file = __builtin_FILE(), unsigned line = __builtin_LINE()) const {
    log({std::string(key), config_read::text, nullptr, {}, std::string(fallback), {}, {}, {file, line}});
    return value_or(key, fallback);
  }
  /// The value of `key` as a C: an element of class C, a literal of datatype C, or a term. Bind it with
  /// specify<>; the launch check holds it against C, `spec`, the scene and the child parameter it is bound to.
  template <parameter_type C>
  [[nodiscard]] configured<C> get(std::string_view key, config_spec spec = {}, const char* file = __builtin_FILE(),
                                  unsigned line = __builtin_LINE()) const {
    constexpr param_type t = param_type_of<C>();
    constexpr config_read read = t == param_type::element   ? config_read::element
                                 : t == param_type::literal ? config_read::literal
                                                            : config_read::term;
    log({std::string(key),
         read,
         &class_node_of<C>,
         {},
         optional_string(spec.fallback),
         spec.min,
         spec.max,
         {file, line}});
    return {key_view(key), value_or(key, spec.fallback.value_or(std::string_view()))};
  }
  /// The value of `key`, one of `alternatives` (or `fallback`): where a tree's shape depends on
  /// configuration. The launch check traces expand() once with each alternative.
  [[nodiscard]] const std::string& choice(std::string_view key, std::initializer_list<std::string_view> alternatives,
                                          std::optional<std::string_view> fallback = std::nullopt,
                                          const char* file = __builtin_FILE(), unsigned line = __builtin_LINE()) const {
    config_use u{std::string(key), config_read::choice, nullptr, {}, optional_string(fallback), {}, {}, {file, line}};
    for (std::string_view a : alternatives) u.alternatives.emplace_back(a);
    log(std::move(u));
    return value_or(key, fallback.value_or(std::string_view()));
  }

  // ---- what the launcher reads ------------------------------------------------------------------------
  /// The entry that gives `key` (the last one set), or null.
  [[nodiscard]] const entry* find(std::string_view key) const {
    for (auto it = entries_.rbegin(); it != entries_.rend(); ++it)
      if (it->key == key) return &*it;
    return nullptr;
  }
  [[nodiscard]] const std::deque<entry>& entries() const { return entries_; }
  /// A copy with an empty log of reads, and with each key of `fixed` reading as its value: how the launch
  /// check traces one alternative of a choice.
  [[nodiscard]] LaunchConfig traced(std::map<std::string, std::string> fixed = {}) const {
    LaunchConfig c;
    c.entries_ = entries_;
    c.fixed_ = std::make_shared<const std::map<std::string, std::string>>(std::move(fixed));
    return c;
  }
  /// Every read since this configuration (or its traced() copy) was made, in order.
  [[nodiscard]] const std::vector<config_use>& uses() const { return *uses_; }

 private:
  // deques: adding a value never moves the ones handed out.
  std::deque<entry> entries_;
  std::shared_ptr<const std::map<std::string, std::string>> fixed_ =
      std::make_shared<const std::map<std::string, std::string>>();
  std::shared_ptr<std::deque<std::string>> kept_ = std::make_shared<std::deque<std::string>>();
  std::shared_ptr<std::vector<config_use>> uses_ = std::make_shared<std::vector<config_use>>();

  static std::optional<std::string> optional_string(std::optional<std::string_view> s) {
    return s ? std::optional<std::string>(std::string(*s)) : std::nullopt;
  }
  void log(config_use u) const { uses_->push_back(std::move(u)); }
  const std::string& value_or(std::string_view key, std::string_view fallback) const {
    if (auto it = fixed_->find(std::string(key)); it != fixed_->end()) return it->second;
    if (const entry* e = find(key)) return e->value;
    return kept_->emplace_back(fallback);
  }
  std::string_view key_view(std::string_view key) const { return kept_->emplace_back(key); }
};

}  // namespace ezs
