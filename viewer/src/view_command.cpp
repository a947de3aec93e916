#include "ezskiros/viewer/view_command.hpp"

#include <filesystem>

#include "ezskiros/ontology/atomic_file.hpp"
#include "ezskiros/ontology/diagnostics.hpp"
#include "html_page.hpp"
#include "plots.hpp"
#include "record_file.hpp"

namespace ezs::viewer {

std::string default_html_path(const std::string& record_path) {
  if (record_path.size() > 5 && record_path.ends_with(".json"))
    return record_path.substr(0, record_path.size() - 5) + ".html";
  return record_path + ".html";
}

void write_view(const std::string& record_path, const std::string& html_path) {
  const RecordFile record = read_record(record_path);
  const std::string title =
      std::filesystem::path(record_path).filename().string() + ": " + record.json["outcome"].get<std::string>();
  ontology::write_atomically(html_path, render_page(record.text, title), "the page");
}

std::vector<std::string> write_record_plots(const std::string& record_path, const std::string& dir,
                                            const std::string& stem) {
  return write_plots(read_record(record_path), dir, stem);
}

}  // namespace ezs::viewer
