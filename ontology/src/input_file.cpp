#include "ezskiros/ontology/input_file.hpp"

#include <fstream>
#include <sstream>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/limits.hpp"

namespace ezs::ontology {

std::string read_input_file(const std::string& path, std::size_t limit) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0}, "cannot open file");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size > 0 && static_cast<std::size_t>(size) > limit)
    throw InputError({path, 0}, "a file of " + std::to_string(size) + " bytes; " + limits::limit_text(limit));
  in.seekg(0, std::ios::beg);
  std::ostringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  if (s.size() > limit)  // not seekable (a pipe): measured as read
    throw InputError({path, 0}, "a file of " + std::to_string(s.size()) + " bytes; " + limits::limit_text(limit));
  return s;
}

}  // namespace ezs::ontology
