// The ontology the skill library was compiled against, as the launch checks compare it with the one loaded
// (the project's generated digest): the one definition every command, test and benchmark uses.
#pragma once

#include <ezskiros/onto/skiros_digest.hpp>

#include <iterator>

#include "ezskiros/runtime/launch_checker.hpp"

namespace ezs::library {

inline runtime::CompiledOntology compiled_ontology() {
  return {ezs_gen_skiros::digest_fingerprint, ezs_gen_skiros::digest, std::size(ezs_gen_skiros::digest)};
}

}  // namespace ezs::library
