// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// A skill of one parameter used as a truth value: it used to convert through its parameter's lookup conversion,
// which is never defined, so the program compiled and failed to link.
// EXPECT-GCC: use of deleted function 'ezs::skill_base::operator bool\(\) const'
// EXPECT-GCC: a skill is no truth value: docs/troubleshooting.md#skill-as-bool
// EXPECT-CLANG: attempt to use a deleted function
// EXPECT-CLANG: a skill is no truth value: docs/troubleshooting.md#skill-as-bool
// EXPECT-CLANGD: attempt to use a deleted function
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Fetch : ezs::Skill<Fetch> {
  static constexpr std::string_view name = "fetch";
  EZS_REQUIRED(skiros::Location, Where);
  constexpr void description() {}
};
EZS_SKILL_CHECK(Fetch);

int started(const Fetch& fetch) {
#ifdef EZS_CLEAN_TWIN
  return static_cast<int>(fetch.param_count());
#else
  if (fetch) return 1;
  return 0;
#endif
}
