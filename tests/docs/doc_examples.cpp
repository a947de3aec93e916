// Compiles every ```cpp block of the given Markdown files, as Hana compiles its documentation examples:
// documentation that does not compile is a failing test. ```c++ blocks (mistakes shown on purpose) are skipped.
//   doc_examples <compiler> <work-dir> -I<dir>... -- <file.md>...
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: doc_examples <compiler> <work-dir> -I<dir>... -- <file.md>...\n";
    return 2;
  }
  const std::string compiler = argv[1];
  const std::filesystem::path work = argv[2];
  std::string flags = "-std=c++20 -fsyntax-only -Wall -Wextra -Wpedantic -Werror";
  int i = 3;
  for (; i < argc && std::string(argv[i]) != "--"; ++i) flags += std::string(" ") + argv[i];
  std::filesystem::create_directories(work);
  int examples = 0, failures = 0;
  for (++i; i < argc; ++i) {
    std::ifstream in(argv[i]);
    if (!in) {
      std::cerr << argv[i] << ": cannot open\n";
      return 2;
    }
    std::string line, code;
    int n = 0, start = 0;
    bool inside = false;
    while (std::getline(in, line)) {
      ++n;
      if (!inside && line.rfind("```cpp", 0) == 0) {
        inside = true;
        start = n;
        code.clear();
      } else if (inside && line.rfind("```", 0) == 0) {
        inside = false;
        ++examples;
        const auto file =
            work / (std::filesystem::path(argv[i]).stem().string() + "_" + std::to_string(start) + ".cpp");
        std::ofstream(file) << "#line " << start + 1 << " \"" << argv[i] << "\"\n" << code;
        const std::string cmd = compiler + " " + flags + " " + file.string() + " 2>&1";
        if (std::system(cmd.c_str()) != 0) {
          std::cerr << argv[i] << ":" << start << ": this example does not compile with " << compiler << "\n";
          ++failures;
        }
      } else if (inside) {
        code += line + "\n";
      }
    }
  }
  std::cout << examples << " examples, " << failures << " failed\n";
  return failures == 0 && examples > 0 ? 0 : 1;
}
