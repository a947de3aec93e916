#include <CLI/CLI.hpp>
#include <ostream>

#include "ezskiros/app/launch_commands.hpp"
#include "ezskiros/library/compiled_ontology.hpp"
#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/runtime/check_command.hpp"
#include "launch_options.hpp"

namespace ezs::app {

std::string default_ontology() {
  return runtime::data_file("ezskiros.ttl", EZS_DEFAULT_ONTOLOGY);
}

runtime::CompiledOntology compiled_ontology() {
  return library::compiled_ontology();
}

Subcommand check_command(const runtime::SkillRegistry& skills) {
  return {"check", "the launch-time checks only", [&skills](CLI::App& sub, Streams io, auto code) {
            sub.footer(
                "The launch-time checks of a scene and a task against the skills and the ontology. Exit 0: clean; "
                "1: problems found; 2: unusable input; 64: usage error.");
            auto o = std::make_shared<runtime::LaunchOptions>();
            auto config = std::make_shared<std::vector<std::string>>();
            add_launch_options(sub, *o, *config, true);
            sub.callback([o, config, io, code, &skills] {
              apply_config(*config, *o);
              try {
                const runtime::Report report = runtime::check(*o, skills, compiled_ontology(), default_ontology());
                io.out << (o->format == "json" ? runtime::format_json(report) : runtime::format_text(report));
                *code = report.has_errors() ? exit_code::problems : exit_code::ok;
              } catch (const ontology::InputError& e) {
                io.err << e.what() << "\n";
                *code = exit_code::unusable_input;
              }
            });
          }};
}

}  // namespace ezs::app
