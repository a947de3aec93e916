// Compiles every ```cpp block of the given Markdown files, as Hana compiles its documentation examples:
// documentation that does not compile is a failing test. A ```cpp compile-fail block (a mistake shown on
// purpose) must fail to compile, with the first error in it at its line marked `// <- error`, as the
// compile-fail tests require. A ```c++ fence would be compiled by nobody: it is refused.
//   doc_examples <compiler> <work-dir> -I<dir>... -- <file.md>...
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Compiles one example; false (with the reason on stderr) if it does not do what its fence says.
bool check_example(const std::string& compiler, const std::string& flags, const std::filesystem::path& work,
                   const std::string& md, int start, const std::string& code, bool must_fail, int marked) {
  const auto stem = work / (std::filesystem::path(md).stem().string() + "_" + std::to_string(start));
  const auto file = stem.string() + ".cpp", log = stem.string() + ".log";
  std::ofstream(file) << "#line " << start + 1 << " \"" << md << "\"\n" << code;
  const std::string cmd = compiler + " " + flags + " " + file + " > " + log + " 2>&1";
  const bool compiled = std::system(cmd.c_str()) == 0;
  const std::string out = slurp(log);
  if (!must_fail) {
    if (!compiled)
      std::cerr << md << ":" << start << ": this example does not compile with " << compiler << "\n" << out;
    return compiled;
  }
  if (compiled) {
    std::cerr << md << ":" << start << ": this compile-fail example compiles with " << compiler << "\n";
    return false;
  }
  if (marked == 0) {
    std::cerr << md << ":" << start << ": a compile-fail example marks its wrong line with `// <- error`\n";
    return false;
  }
  // The first line of the example the compiler names (an error there, or where a check in a header was
  // evaluated from: `in 'constexpr' expansion of ...`) is the marked one.
  std::smatch m;
  const std::regex first(std::regex_replace(md, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") + ":([0-9]+):[0-9]+:");
  const int at = std::regex_search(out, m, first) ? std::stoi(m[1]) : 0;
  if (at != marked) {
    std::cerr << md << ":" << start << ": the first error with " << compiler << " is at line " << at
              << ", not at the marked line " << marked << ":\n"
              << out;
    return false;
  }
  return true;
}

}  // namespace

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
    int n = 0, start = 0, marked = 0;
    bool inside = false, must_fail = false;
    while (std::getline(in, line)) {
      ++n;
      if (!inside && line.rfind("```c++", 0) == 0) {
        std::cerr << argv[i] << ":" << n
                  << ": a ```c++ block is compiled by nobody: use ```cpp or ```cpp compile-fail\n";
        ++failures;
      } else if (!inside && line.rfind("```cpp", 0) == 0) {
        inside = true;
        must_fail = line == "```cpp compile-fail";
        start = n;
        marked = 0;
        code.clear();
      } else if (inside && line.rfind("```", 0) == 0) {
        inside = false;
        ++examples;
        failures += check_example(compiler, flags, work, argv[i], start, code, must_fail, marked) ? 0 : 1;
      } else if (inside) {
        if (line.find("// <- error") != std::string::npos) marked = n;
        code += line + "\n";
      }
    }
  }
  std::cout << examples << " examples, " << failures << " failed\n";
  return failures == 0 && examples > 0 ? 0 : 1;
}
