// A parameter's type must be a class of a generated ontology, an XSD datatype or an ontology-term type.
// EXPECT-ALL: parameter_type
// EXPECT-GCC: not_a_parameter_type.cpp:17:3: note: in expansion of macro 'EZS_REQUIRED'
// EXPECT-GCC: requires  parameter_type<Class> class ezs::param'
// EXPECT-GCC: required for the satisfaction of 'parameter_type<Class>' .with Class = int.
// EXPECT-CLANG: constraints not satisfied for class template 'param' .with Tag = Lift::ezs_param_Count, Class = int
// EXPECT-CLANG: because 'int' does not satisfy 'parameter_type'
// EXPECT-CLANGD: Line [0-9]+: constraints not satisfied for class template 'param'
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Lift : ezs::Skill<Lift> {
  static constexpr std::string_view name = "lift";
#ifdef EZS_CLEAN_TWIN
  EZS_REQUIRED(skiros::Product, Count);
#else
  EZS_REQUIRED(int, Count);  // the error (g++ reports it in the macro, with a note at this line)
#endif

  constexpr void description() {}
};
