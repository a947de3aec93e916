// The whole-description rules at launch: the reporter that turns what description_rules.hpp finds into
// messages (the compile-time reporter turns the same findings into compiler errors). Each message names the
// skill, the parameter and the troubleshooting section, and points at the line the condition was written on.
#pragma once

#include <string>
#include <vector>

#include <ezskiros/dsl/condition_text.hpp>
#include <ezskiros/dsl/trace.hpp>

namespace ezs {

struct description_problem {
  std::string code;  // the troubleshooting section: unlinked-inferred, contradiction, ...
  std::string file;
  unsigned line = 0;
  std::string message;
};

namespace detail {
inline const char* set_name(condition_set_id s) {
  return s == condition_set_id::pre ? "pre" : s == condition_set_id::hold ? "hold" : "post";
}
inline std::string describe(const skill_info& t, const condition_record& c) {
  return condition_text(c, t.params, t.param_count);
}
}  // namespace detail

/// Collects the findings of the rules on one trace as messages.
class description_reporter {
 public:
  explicit description_reporter(const skill_info& t) : trace_(t) {}

  void duplicate_name(int p, int first) {
    const param_record& r = param(p);
    add("duplicate-parameter", r.at,
        "skill '" + std::string(trace_.name) + "': parameter '" + std::string(r.name) +
            "' is declared twice (first at line " + std::to_string(param(first).at.line) + ")");
  }
  void unlinked_inferred(int p) {
    const param_record& r = param(p);
    add("unlinked-inferred", r.at,
        "skill '" + std::string(trace_.name) + "': inferred parameter '" + std::string(r.name) + "' (" +
            std::string(r.cls->curie) +
            ") is not linked to a required or optional parameter by any pre-condition; it cannot be grounded");
  }
  void contradiction(condition_set_id s, int first, int second) {
    const condition_record& a = trace_.set(s)[static_cast<std::size_t>(first)];
    const condition_record& b = trace_.set(s)[static_cast<std::size_t>(second)];
    add("contradiction", b.at,
        "skill '" + std::string(trace_.name) + "': " + detail::set_name(s) + "-condition " +
            detail::describe(trace_, b) + " contradicts " + detail::describe(trace_, a) + " (line " +
            std::to_string(a.at.line) + ")");
  }
  void functional_conflict(condition_set_id s, int first, int second) {
    const condition_record& a = trace_.set(s)[static_cast<std::size_t>(first)];
    const condition_record& b = trace_.set(s)[static_cast<std::size_t>(second)];
    add("functional-conflict", b.at,
        "skill '" + std::string(trace_.name) + "': " + std::string(b.property->curie) + " is functional, but the " +
            detail::set_name(s) + "-conditions give parameter '" + std::string(param(b.subject).name) +
            "' two values: " + detail::describe(trace_, a) + " (line " + std::to_string(a.at.line) + ") and " +
            detail::describe(trace_, b));
  }
  void generated_not_optional(int i) {
    const condition_record& c = trace_.set(condition_set_id::post)[static_cast<std::size_t>(i)];
    const param_record& r = param(c.subject);
    add("generate-not-optional", c.at,
        "skill '" + std::string(trace_.name) + "': post-condition " + detail::describe(trace_, c) + " generates " +
            (r.kind == param_kind::required ? "required"
             : r.kind == param_kind::robot  ? "robot"
                                            : "inferred") +
            " parameter '" + std::string(r.name) +
            "', an element that exists before the skill starts; declare it EZS_OPTIONAL");
  }

  [[nodiscard]] const std::vector<description_problem>& problems() const { return problems_; }

 private:
  const skill_info& trace_;
  std::vector<description_problem> problems_;

  const param_record& param(int i) const { return trace_.params[static_cast<std::size_t>(i)]; }
  void add(const char* code, source_line at, std::string message) {
    problems_.push_back({code, at.file, at.line, std::move(message) + " [docs/troubleshooting.md#" + code + "]"});
  }
};

/// Runs every whole-description rule on a trace, as the compiler does on the skill type.
inline std::vector<description_problem> check_trace(const skill_info& t) {
  description_reporter report(t);
  const description_view view = t.view();
  rules::all(view, report);
  return report.problems();
}

}  // namespace ezs
