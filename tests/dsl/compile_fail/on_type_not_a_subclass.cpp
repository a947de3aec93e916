// on_type narrows a parameter to a subclass of its class; skiros:Location is not a subclass of skiros:Product.
// EXPECT-ALL: on_type
// EXPECT-GCC: narrows<Type, Subject>
// EXPECT-GCC: Type = skiros::Location
// EXPECT-CLANG: because 'narrows<skiros::Location, ezs::param<Lift::ezs_param_Object, skiros::Manipulatable
// EXPECT-CLANGD: Line [0-9]+: no matching function for call to 'on_type'
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Lift : ezs::Skill<Lift> {
  static constexpr std::string_view name = "lift";
  EZS_REQUIRED(skiros::Manipulatable, Object);

  constexpr void description() {
#ifdef EZS_CLEAN_TWIN
    pre += ezs::on_type<skiros::Product>(Object);
#else
    pre += ezs::on_type<skiros::Location>(Object);  // <- error
#endif
  }
};
