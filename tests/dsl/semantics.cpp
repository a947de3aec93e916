// Type-level checks behave as OWL subsumption says: unions in domain/range, subclass chains, multiple
// inheritance, equivalent classes, inherited typing of sub-properties, and no constraint without
// domain/range. Over tests/ontology/data/base.owl + typing_extra.ttl.
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/semantics.hpp>

namespace {
struct Tag {
  [[maybe_unused]] static constexpr std::string_view name = "x";
};
template <class C>
using P = ezs::param<Tag, C, ezs::param_kind::required>;

template <class S, class O>
concept can_hold = requires(const S& s, const O& o) {
  s.holds(o);
};
template <class S, class O>
concept can_grip = requires(const S& s, const O& o) {
  s.grips(o);
};
template <class S, class O>
concept can_relate = requires(const S& s, const O& o) {
  s.relates(o);
};
template <class S, class O>
concept can_be_held_by = requires(const S& s, const O& o) {
  s.heldBy(o);
};
template <class S, class V>
concept can_weigh = requires(const S& s, const V& v) {
  s.weight() < v;
};
}  // namespace

// holds: domain Gadget ∪ Place, range Tool.
static_assert(can_hold<P<base::Gadget>, P<base::Tool>>);
static_assert(can_hold<P<base::Place>, P<base::Tool>>);
static_assert(!can_hold<P<base::Tool>, P<base::Tool>>);      // Tool is in neither member of the union
static_assert(!can_hold<P<base::Gadget>, P<base::Gadget>>);  // range
static_assert(!can_hold<P<base::Thing1>, P<base::Tool>>);    // a superclass is not enough
// Multiple inheritance: a MultiTool is a Gadget and a Tool.
static_assert(can_hold<P<base::MultiTool>, P<base::MultiTool>>);
// Equivalent classes: Spot ≡ Position ⊑ Place.
static_assert(can_hold<P<base::Spot>, P<base::Tool>>);
static_assert(can_hold<P<base::Position>, P<base::Tool>>);
// grips ⊑ holds and has no typing of its own: it inherits holds' domain and range.
static_assert(can_grip<P<base::Gadget>, P<base::Tool>>);
static_assert(!can_grip<P<base::Tool>, P<base::Tool>>);
// relates is typed only by the extra file: Tool -> Place.
static_assert(can_relate<P<base::MultiTool>, P<base::Spot>>);
static_assert(!can_relate<P<base::Place>, P<base::Spot>>);
// heldBy has no domain or range (owl:inverseOf does not type it): no constraint.
static_assert(can_be_held_by<P<base::Thing1>, P<base::Place>>);
// weight: xsd:float, no domain.
static_assert(can_weigh<P<base::Place>, double>);
static_assert(can_weigh<P<base::Place>, int>);
static_assert(!can_weigh<P<base::Place>, const char*>);
static_assert(!can_weigh<P<base::Place>, bool>);

int main() {
  return 0;
}
