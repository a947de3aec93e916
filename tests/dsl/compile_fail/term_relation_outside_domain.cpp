// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// The EzSkiROS paper's Listing 2, with the wrong property: wm_set_relation's description says Relation relates
// Src to Dst; specify<"Relation">(cora::robotPart{}) with Src a Product: robotPart's domain is sumo:Device.
// EXPECT-ALL: robotPart
// EXPECT-GCC: no matching function for call to 'child<WmSetRelation>
// EXPECT-GCC: term_subject_in_domain<Property, SubjectClass>. .with Property = cora::robotPart; SubjectClass = skiros::Product.
// EXPECT-GCC: C = skiros::Product. Required = sumo::Device
// EXPECT-CLANG: no matching function for call to 'child'
// EXPECT-CLANG: because 'term_subject_in_domain<cora::robotPart, skiros::Product>' evaluated to false
// EXPECT-CLANG: class_is_subsumed_by<Product, Device>::value' evaluated to false
// EXPECT-CLANGD: Line [0-9]+: no matching function for call to 'child'
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct WmSetRelation : ezs::Skill<WmSetRelation> {
  static constexpr std::string_view name = "wm_set_relation";
  EZS_REQUIRED(sumo::Object, Src);
  EZS_REQUIRED(ezs::property_term, Relation);
  EZS_REQUIRED(sumo::Object, Dst);
  constexpr void description() { Relation.relates(Src, Dst); }
};

struct PlaceOn : ezs::Skill<PlaceOn> {
  static constexpr std::string_view name = "place_on";
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(skiros::TableSpot, Spot);
  constexpr void description() {}
  constexpr auto expand() const {
#ifdef EZS_CLEAN_TWIN
    return ezs::child<WmSetRelation>(ezs::remap<"Src">(Object), ezs::specify<"Relation">(skiros::at{}), ezs::remap<"Dst">(Spot));
#else
    return ezs::child<WmSetRelation>(ezs::remap<"Src">(Object), ezs::specify<"Relation">(cora::robotPart{}), ezs::remap<"Dst">(Spot));  // <- error
#endif
  }
};
EZS_SKILL_CHECK(PlaceOn);
