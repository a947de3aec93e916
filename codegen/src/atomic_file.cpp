#include "ezskiros/codegen/atomic_file.hpp"

#include <cstdio>
#include <fstream>

#include "ezskiros/codegen/diagnostics.hpp"

namespace ezs::codegen {

void write_atomically(const std::string& path, const std::string& text, const std::string& what) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw InputError({path, 0}, "cannot write " + what);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError({path, 0}, "cannot write " + what);
  }
}

}  // namespace ezs::codegen
