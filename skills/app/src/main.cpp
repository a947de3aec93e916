// `ezskiros`: every command, with the skill library built in (docs/commands.md).
#include <ezskiros/library/registry.hpp>

#include <iostream>

#include "ezskiros/app/command_line.hpp"
#include "ezskiros/app/gen_command.hpp"
#include "ezskiros/app/launch_commands.hpp"
#ifdef EZS_WITH_VIEWER
#include "ezskiros/app/view_commands.hpp"
#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/viewer/view_command.hpp"
#endif

namespace {
// The demo's replay page, next to its record.
void write_page(const std::string& record) {
#ifdef EZS_WITH_VIEWER
  const std::string html = ezs::viewer::default_html_path(record);
  try {
    ezs::viewer::write_view(record, html);
    std::cout << "viewer written to " << ezs::ontology::one_line(html) << " (open it in a browser)\n";
  } catch (const ezs::ontology::InputError& e) {
    std::cerr << e.what() << "\n";
  }
#else
  (void)record;
#endif
}
}  // namespace

int main(int argc, char** argv) {
  static const ezs::runtime::SkillRegistry skills = ezs::library::registry();
  ezs::app::Program program{"ezskiros", {ezs::app::gen_command(), ezs::app::check_command(skills)}, ""};
#ifdef EZS_WITH_SIM
  program.commands.push_back(ezs::app::run_command(skills));
  program.commands.push_back(ezs::app::demo_command(skills, write_page));
#endif
#ifdef EZS_WITH_VIEWER
  program.commands.push_back(ezs::app::view_command());
  program.commands.push_back(ezs::app::plot_command());
#endif
  return ezs::app::run(program, ezs::app::arguments(argc, argv), std::cout, std::cerr);
}
