// The one way a condition is written in a message, by the description rules at launch
// (description_report.hpp), grounding and the executor: as the user wrote it in the DSL, with CURIEs for
// properties and classes (`~Gripper.skiros:contain(Object)`, `Gripper.skiros:ContainerState() == "Empty"`).
#pragma once

#include <cstdio>
#include <string>

#include <ezskiros/dsl/records.hpp>

namespace ezs {

/// `c` over the parameters `params[0..n)` (an index past them prints as "?").
inline std::string condition_text(const condition_record& c, const param_record* params, std::size_t n) {
  auto name = [&](int p) {
    return p >= 0 && static_cast<std::size_t>(p) < n ? std::string(params[p].name) : std::string("?");
  };
  const std::string neg = c.positive ? "" : "~";
  static const char* const ops[] = {"==", "!=", "<", "<=", ">", ">="};
  switch (c.kind) {
    case condition_kind::relation:
      return neg + name(c.subject) + "." + std::string(c.property->curie) + "(" + name(c.object) + ")";
    case condition_kind::data: {
      std::string value;
      if (c.value.kind == value_kind::string) {
        value = "\"" + std::string(c.value.text) + "\"";
      } else if (c.value.kind == value_kind::boolean) {
        value = c.value.boolean ? "true" : "false";
      } else {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", c.value.number);
        value = buf;
      }
      const std::string head = neg + name(c.subject) + "." + std::string(c.property->curie) + "()";
      return c.value.kind == value_kind::any ? head : head + " " + ops[static_cast<int>(c.op)] + " " + value;
    }
    case condition_kind::has_property:
      return neg + "has_property<" + std::string(c.property->curie) + ">(" + name(c.subject) + ")";
    case condition_kind::is_specified:
      return neg + "is_specified(" + name(c.subject) + ")";
    case condition_kind::on_type:
      return neg + "on_type<" + std::string(c.type->curie) + ">(" + name(c.subject) + ")";
    case condition_kind::any_of:
      return "any_of(...)";
    case condition_kind::abstract_relation:
      return neg + "abstract_relation<" + std::string(c.property->curie) + ">(" + name(c.subject) + ", " +
             name(c.object) + ")";
    case condition_kind::generate:
      return neg + "generate(" + name(c.subject) + ")";
  }
  return "?";
}

}  // namespace ezs
