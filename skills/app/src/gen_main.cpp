// `ezskiros-gen`: `ezskiros gen` alone, for builds (ezskiros_add_ontology) that need no skills.
#include <iostream>

#include "ezskiros/app/command_line.hpp"
#include "ezskiros/app/gen_command.hpp"

int main(int argc, char** argv) {
  const ezs::app::Program program{"ezskiros-gen", {ezs::app::gen_command()}, "gen"};
  return ezs::app::run(program, ezs::app::arguments(argc, argv), std::cout, std::cerr);
}
