// ezskiros-gen: OWL ontologies to a C++ header. The same as `ezskiros gen`.
#include <iostream>
#include <string>
#include <vector>

#include "ezskiros/codegen/generate.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return ezs::codegen::generator_main(args, std::cout, std::cerr);
}
