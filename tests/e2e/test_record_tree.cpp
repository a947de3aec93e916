// The run record's tree: the nodes the executor built before the first tick, and those of a tree built at start
// (ExecutionObserver::on_subtree), each once however often its compound starts.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "ezskiros/library/recorder.hpp"

TEST_CASE("the record lists a tree built at start once, after the tree built at launch") {
  ezs::library::Recorder r(nullptr, true);
  r.on_tree({{"t/a@1", "", "skill", "a"}});
  const std::vector<ezs::runtime::TreeEntry> built = {{"t/a@1/sequence#0", "t/a@1", "sequence", ""},
                                                      {"t/a@1/sequence#0/b#1", "t/a@1/sequence#0", "skill", "b"}};
  r.on_subtree(built);
  r.on_subtree(built);  // the compound started again: the same nodes
  r.on_subtree({{"t/a@1/sequence#0/b#2", "t/a@1/sequence#0", "skill", "b"}});  // again, with one more value
  const nlohmann::json j = nlohmann::json::parse(r.json(1, "success"));
  std::vector<std::string> nodes;
  for (const auto& n : j.at("tree")) nodes.push_back(n.at("node").get<std::string>());
  CHECK(nodes == std::vector<std::string>{"t/a@1", "t/a@1/sequence#0", "t/a@1/sequence#0/b#1", "t/a@1/sequence#0/b#2"});
}
