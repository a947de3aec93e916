#include "ezskiros/runtime/config_traces.hpp"

#include <algorithm>
#include <exception>
#include <functional>

namespace ezs::runtime {

bool same_use(const config_use& a, const config_use& b) {
  return a.key == b.key && a.read == b.read && a.type == b.type && a.alternatives == b.alternatives &&
         a.fallback == b.fallback && a.min == b.min && a.max == b.max && a.at.line == b.at.line &&
         std::string_view(a.at.file) == std::string_view(b.at.file);
}

std::string describe_choices(const std::map<std::string, std::string>& choices) {
  std::string out;
  for (const auto& [k, v] : choices) out += (out.empty() ? "" : ", ") + k + "=" + v;
  return out;
}

ConfigTraces trace_configurations(const RegisteredSkill& skill, const LaunchConfig& config, std::size_t bound) {
  ConfigTraces out;
  // A trace is complete when every choice it read is fixed; an incomplete one names the next choice to
  // branch on. Choices are found as they are read, so a choice inside one alternative is traced only there.
  std::function<void(const std::map<std::string, std::string>&)> explore =
      [&](const std::map<std::string, std::string>& fixed) {
        if (out.traces.size() >= bound) {
          out.cut = true;
          return;
        }
        const LaunchConfig c = config.traced(fixed);
        ConfigTrace t{fixed, {}, {}, {}, {}};
        try {
          t.tree = skill.tree(c);
        } catch (const std::exception& e) {
          t.failure = e.what();
        }
        if (!c.uses().empty()) t.last_read = c.uses().back().at;
        t.uses = c.uses();
        for (const config_use& u : c.uses())
          if (std::none_of(out.uses.begin(), out.uses.end(), [&](const config_use& o) { return same_use(o, u); }))
            out.uses.push_back(u);
        const auto open = std::find_if(c.uses().begin(), c.uses().end(), [&](const config_use& u) {
          return u.read == config_read::choice && !u.alternatives.empty() && fixed.count(u.key) == 0;
        });
        if (open == c.uses().end() || !t.failure.empty()) {
          out.traces.push_back(std::move(t));
          return;
        }
        const config_use choice = *open;
        for (const std::string& alternative : choice.alternatives) {
          std::map<std::string, std::string> next = fixed;
          next.emplace(choice.key, alternative);
          explore(next);
        }
      };
  explore({});
  return out;
}

}  // namespace ezs::runtime
