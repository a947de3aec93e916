# ezskiros_add_ontology(<target> OWL <files...> [NAME <header-name>] [NAMESPACE <ns>] [SEARCH_PATH <dirs...>]
#                       [PRECOMPILE_HEADER])
#
# Generates <build>/<target>/include/ezskiros/onto/<header-name>.hpp from the OWL/Turtle files at build time
# (regenerated whenever an input changes) and makes <target> an INTERFACE library that carries the include
# directory and ezskiros::dsl. <header-name> defaults to <target>.
function(ezskiros_add_ontology target)
  cmake_parse_arguments(ARG "PRECOMPILE_HEADER" "NAME;NAMESPACE" "OWL;SEARCH_PATH" ${ARGN})
  if(NOT ARG_OWL)
    message(FATAL_ERROR "ezskiros_add_ontology(${target}): OWL <files...> is required")
  endif()
  if(NOT ARG_NAME)
    set(ARG_NAME ${target})
  endif()
  if(TARGET ezskiros-gen)
    set(gen $<TARGET_FILE:ezskiros-gen>)
    set(gen_dep ezskiros-gen)
  else()
    set(gen ${EZSKIROS_GEN_EXECUTABLE})
    set(gen_dep ${EZSKIROS_GEN_EXECUTABLE})
  endif()
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/${target}/include)
  set(header ${out_dir}/ezskiros/onto/${ARG_NAME}.hpp)
  set(owl_abs "")
  foreach(f IN LISTS ARG_OWL)
    get_filename_component(abs ${f} ABSOLUTE)
    list(APPEND owl_abs ${abs})
  endforeach()
  set(extra "")
  if(ARG_NAMESPACE)
    list(APPEND extra --namespace ${ARG_NAMESPACE})
  endif()
  foreach(d IN LISTS ARG_SEARCH_PATH)
    get_filename_component(abs ${d} ABSOLUTE)
    list(APPEND extra --search-path ${abs})
  endforeach()
  set(digest ${out_dir}/ezskiros/onto/${ARG_NAME}_digest.hpp)
  add_custom_command(
    OUTPUT ${header} ${digest}
    COMMAND ${gen} --owl ${owl_abs} --out ${out_dir}/ezskiros/onto --name ${ARG_NAME} --quiet ${extra}
    DEPENDS ${owl_abs} ${gen_dep}
    COMMENT "ezskiros-gen: ${ARG_NAME}.hpp"
    VERBATIM)
  add_custom_target(${target}_generate ALL DEPENDS ${header} ${digest})
  add_library(${target} INTERFACE)
  add_dependencies(${target} ${target}_generate)
  target_include_directories(${target} INTERFACE ${out_dir})
  target_link_libraries(${target} INTERFACE ezskiros::dsl)
  set_target_properties(${target} PROPERTIES EZS_GENERATED_HEADER ${header})
  # PRECOMPILE_HEADER: every target that links <target> compiles the generated header (and the DSL it includes)
  # once, as a precompiled header, and includes it first in each of its C++ sources. A large ontology's header
  # is then parsed once per target instead of once per source (measured in docs/benchmarks.md).
  if(ARG_PRECOMPILE_HEADER)
    target_precompile_headers(${target} INTERFACE $<$<COMPILE_LANGUAGE:CXX>:${header}>)
  endif()
endfunction()
