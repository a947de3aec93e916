// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// Two generated headers whose ontologies overlap (both declare namespace skiros: the real SkiROS2 set, and the
// project's ontology) in one translation unit: the first error names the fix, not a redefined class.
// EXPECT-GCC: error: redefinition of 'struct skiros::ezs_namespace_is_generated_by_one_header_only__see_ontology_codegen_md_overlapping_ontologies'
// EXPECT-CLANG: error: redefinition of 'ezs_namespace_is_generated_by_one_header_only__see_ontology_codegen_md_overlapping_ontologies'
// EXPECT-CLANGD: ezs_namespace_is_generated_by_one_header_only__see_ontology_codegen_md_overlapping_ontologies
#include <ezskiros/onto/skiros2_real.hpp>
#ifndef EZS_CLEAN_TWIN
#include <ezskiros/onto/skiros.hpp>
#endif

int main() {}
