// A parameter's type must be a class of a generated ontology.
// EXPECT-ALL: ontology_class
// EXPECT-GCC: not_an_ontology_class.cpp:16:3: note: in expansion of macro 'EZS_REQUIRED'
// EXPECT-GCC: template constraint failure for 'template<class Tag, class Class, ezs::param_kind Kind>  requires  ontology_class<Class> class ezs::param'
// EXPECT-CLANG: constraints not satisfied for class template 'param' .with Tag = Lift::ezs_param_Count, Class = int
// EXPECT-CLANG: because 'int' does not satisfy 'ontology_class'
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
