// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// A user's skill with a library skill's name: an error, never a silent replacement of the library's.
// EXPECT-ALL: no_two_skills_share_a_name<
// EXPECT-GCC: no matching function for call to 'launch<MyPick>\(int&, char\*\*&\)'
// EXPECT-CLANG: no matching function for call to 'launch'
// EXPECT-CLANGD: Line [0-9]+: no matching function for call to 'launch'

#include <ezskiros/launch.hpp>

struct MyPick : ezs::Skill<MyPick> {
#ifdef EZS_CLEAN_TWIN
  static constexpr std::string_view name = "my_pick";
#else
  static constexpr std::string_view name = "pick";
#endif
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  constexpr void description() {}
  constexpr auto expand() const { return ezs::sequence_star(ezs::child<ezs::library::GripperOpen>()); }
};

int main(int argc, char** argv) {
  return ezs::launch<MyPick>(argc, argv);  // <- error
}
