#include "ezskiros/app/gen_command.hpp"

#include <CLI/CLI.hpp>

#include "ezskiros/codegen/generate.hpp"

namespace ezs::app {

Subcommand gen_command() {
  return {"gen", "generate C++ headers from OWL/Turtle ontologies", [](CLI::App& sub, Streams io, auto code) {
            auto o = std::make_shared<codegen::GenOptions>();
            sub.footer(
                "Generates DIR/NAME.hpp and DIR/NAME_digest.hpp from OWL RDF/XML or Turtle files and the ontologies "
                "they import (found among the files given or on the search path). Exit 0: written; 2: unusable "
                "input (nothing written); 3: the header was replaced but not its digest; 64: usage error.");
            sub.add_option("--owl", o->files, "ontology files (RDF/XML or Turtle)")->required()->expected(1, -1);
            sub.add_option("--out", o->out_dir, "the directory to write to")->required();
            sub.add_option("--name", o->name, "the header's name (default: the first file's name)")
                ->each([o](const std::string&) { o->name_given = true; });
            sub.add_option("--namespace", o->outer_namespace, "a C++ namespace around every prefix namespace");
            sub.add_option("--search-path", o->search_path, "a directory where owl:imports are looked for")->take_all();
            sub.add_flag("--quiet", o->quiet, "print no renamings and no summary");
            sub.callback([o, io, code, &sub] {
              if (const std::string problem = codegen::check_gen_options(*o); !problem.empty())
                throw CLI::ValidationError(problem);
              *code = codegen::generate(*o, io.out, io.err);
              (void)sub;
            });
          }};
}

}  // namespace ezs::app
