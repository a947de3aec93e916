// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// A remap of a parameter two skills up the chain of extensions, declared in a private section: its declared type
// is still found (param_tag.hpp), so a value of a class it cannot take is refused at the child<> call, and the
// diagnostic names the parameter's own class. Both skills in between declare parameters of their own, which a
// lookup through static members would have hidden.
// EXPECT-GCC: no matching function for call to 'child<MoveVerySlowly>
// EXPECT-GCC: binding_check<Kind, Value, ChildParameterType>::fits .with Kind = ezs::binds_a_parameter. Value = skiros::Product. ChildParameterType = skiros::Location.' evaluated to 'false'
// EXPECT-CLANG: binding_check<binds_a_parameter, Product, Location>::fits' evaluated to false
// EXPECT-CLANGD: Line [0-9]+: no matching function for call to 'child'
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

class Move : public ezs::Skill<Move> {
  EZS_REQUIRED(skiros::Location, Target);

 public:
  static constexpr std::string_view name = "move";
  constexpr void description() {}
};
struct MoveSlowly : Move {
  static constexpr std::string_view name = "move_slowly";
  EZS_REQUIRED(ezs::xsd::float_, Speed, 0.1);
  constexpr void description() { Move::description(); }
};
struct MoveVerySlowly : MoveSlowly {
  static constexpr std::string_view name = "move_very_slowly";
  EZS_REQUIRED(ezs::xsd::float_, Pause, 1.0);
  constexpr void description() { MoveSlowly::description(); }
};

struct Deliver : ezs::Skill<Deliver> {
  static constexpr std::string_view name = "deliver";
  EZS_REQUIRED(skiros::Location, Goal);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  constexpr auto expand() const {
#ifdef EZS_CLEAN_TWIN
    return ezs::child<MoveVerySlowly>(ezs::remap<"Target">(Goal), ezs::specify<"Speed">(0.5), ezs::specify<"Pause">(2.0));
#else
    return ezs::child<MoveVerySlowly>(ezs::remap<"Target">(Object), ezs::specify<"Speed">(0.5));  // <- error
#endif
  }
};
EZS_SKILL_CHECK(Deliver);
