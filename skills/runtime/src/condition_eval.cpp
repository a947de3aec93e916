#include "ezskiros/runtime/condition_eval.hpp"

#include <charconv>
#include <cstdlib>

namespace ezs::runtime {

namespace {
bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}
template <class T>
bool apply(compare_op op, const T& a, const T& b) {
  switch (op) {
    case compare_op::eq:
      return a == b;
    case compare_op::ne:
      return !(a == b);
    case compare_op::lt:
      return a < b;
    case compare_op::le:
      return a <= b;
    case compare_op::gt:
      return a > b;
    case compare_op::ge:
      return a >= b;
  }
  return false;
}
}  // namespace

int first_false(const WorldModel& world, const condition_record* set, std::size_t size, const Binding& binding) {
  for (std::size_t i = 0; i < size; ++i) {
    if (evaluate(world, set, i, binding) == Truth::no) return static_cast<int>(i);
    if (set[i].kind == condition_kind::any_of) i += set[i].alternatives;
  }
  return -1;
}

bool compare_literal(const Literal& have, compare_op op, const literal_value& want) {
  switch (want.kind) {
    case value_kind::number:
    case value_kind::integer: {
      double v = 0;
      return parse_number(have.lexical, v) && apply(op, v, want.number);
    }
    case value_kind::boolean: {
      if (have.lexical != "true" && have.lexical != "false" && have.lexical != "1" && have.lexical != "0") return false;
      const bool v = have.lexical == "true" || have.lexical == "1";
      return apply(op, v, want.boolean);
    }
    default:
      return apply(op, std::string_view(have.lexical), std::string_view(want.text));
  }
}

Truth evaluate(const WorldModel& world, const condition_record* set, std::size_t i, const Binding& binding) {
  const condition_record& c = set[i];
  auto bound = [&](int p) -> const std::string* {
    if (p < 0 || static_cast<std::size_t>(p) >= binding.size() || binding[static_cast<std::size_t>(p)].empty())
      return nullptr;
    return &binding[static_cast<std::size_t>(p)];
  };
  auto result = [&](bool holds) { return holds == c.positive ? Truth::yes : Truth::no; };
  switch (c.kind) {
    case condition_kind::any_of: {
      bool unknown = false;
      for (std::size_t k = 1; k <= c.alternatives; ++k) {
        const Truth t = evaluate(world, set, i + k, binding);
        if (t == Truth::yes) return Truth::yes;
        unknown |= t == Truth::unknown;
      }
      return unknown ? Truth::unknown : Truth::no;
    }
    case condition_kind::is_specified:
      return result(bound(c.subject) != nullptr);
    case condition_kind::generate: {
      // Unbound is false, not unknown: the skill was to bind it to the element it created.
      const std::string* s = bound(c.subject);
      return result(s != nullptr && world.find(*s) != nullptr);
    }
    default:
      break;
  }
  const std::string* s = bound(c.subject);
  if (s == nullptr) return Truth::unknown;
  const Element* e = world.find(*s);
  switch (c.kind) {
    case condition_kind::relation: {
      const std::string* o = bound(c.object);
      if (o == nullptr) return Truth::unknown;
      return result(world.holds(*s, std::string(c.property->iri), *o));
    }
    case condition_kind::data: {
      if (e == nullptr) return result(false);
      bool any = false;
      for (const DataValue* v : world.values(*e, std::string(c.property->iri)))
        any |= compare_literal(v->value, c.op, c.value);
      return result(any);
    }
    case condition_kind::has_property: {
      if (e == nullptr) return result(false);
      const std::string p(c.property->iri);
      return result(!world.values(*e, p).empty() || !world.objects(*s, p).empty());
    }
    case condition_kind::on_type:
      return result(e != nullptr && world.is_a(*e, std::string(c.type->iri)));
    case condition_kind::abstract_relation: {
      // Between the elements' classes, in the ontology: SkiROS2 asks the same of each parameter's type.
      const std::string* o = bound(c.object);
      if (o == nullptr) return Truth::unknown;
      const Element* eo = world.find(*o);
      return result(e != nullptr && eo != nullptr &&
                    world.ontology().relates_classes(e->type, std::string(c.property->iri), eo->type));
    }
    default:
      return Truth::unknown;
  }
}

}  // namespace ezs::runtime
