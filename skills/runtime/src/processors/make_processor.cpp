#include "ezskiros/runtime/processors.hpp"

namespace ezs::runtime {

std::unique_ptr<BehaviourNode> make_processor(node_kind k, int retries, RunContext& run, std::string path) {
  switch (k) {
    case node_kind::sequence:
      return std::make_unique<Sequence>(run, std::move(path));
    case node_kind::sequence_star:
      return std::make_unique<SequenceStar>(run, std::move(path));
    case node_kind::selector:
      return std::make_unique<Selector>(run, std::move(path));
    case node_kind::selector_star:
      return std::make_unique<SelectorStar>(run, std::move(path));
    case node_kind::parallel_ff:
      return std::make_unique<ParallelFf>(run, std::move(path));
    case node_kind::parallel_fs:
      return std::make_unique<ParallelFs>(run, std::move(path));
    case node_kind::retry_on_fail:
      return std::make_unique<RetryOnFail>(run, std::move(path), retries);
    case node_kind::no_fail:
      return std::make_unique<NoFail>(run, std::move(path));
    case node_kind::skill:
    case node_kind::unset:  // leaves: the executor builds them (skill_node.hpp, unset_node.hpp)
      break;
  }
  return nullptr;
}

}  // namespace ezs::runtime
