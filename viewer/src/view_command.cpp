#include "ezskiros/viewer/view_command.hpp"

#include <filesystem>
#include <ostream>

#include "ezskiros/ontology/atomic_file.hpp"
#include "ezskiros/ontology/diagnostics.hpp"
#include "html_page.hpp"
#include "plots.hpp"
#include "record_file.hpp"

namespace ezs::viewer {

namespace {
constexpr const char* kViewUsage =
    "usage: ezskiros view RECORD [--out FILE.html]\n"
    "  The replay page of a run recorded with `ezskiros run --record` or `ezskiros demo`: one HTML file that\n"
    "  needs no network (three.js is inside). Default: RECORD with .html for .json. Exit 2: unusable record.\n";
constexpr const char* kPlotUsage =
    "usage: ezskiros plot RECORD [--out-dir DIR]\n"
    "  PNG plots of a recorded run with gnuplot: DIR/<name>-joints.png (joint positions against time, with the\n"
    "  limits) and DIR/<name>-planning.png (planning time per motion). Default DIR: the record's directory.\n";

// RECORD plus one "--flag VALUE" option; returns the exit code for a usage error, or -1 to go on.
int parse(const std::vector<std::string>& args, const char* flag, const char* usage, std::string& record,
          std::string& value, std::ostream& out, std::ostream& err) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      out << usage;
      return 0;
    }
    if (args[i] == flag && i + 1 < args.size()) {
      value = args[++i];
    } else if (record.empty() && !args[i].starts_with("--")) {
      record = args[i];
    } else {
      err << "ezskiros: unexpected argument '" << args[i] << "'\n" << usage;
      return 2;
    }
  }
  if (record.empty()) {
    err << "ezskiros: a RECORD file is required\n" << usage;
    return 2;
  }
  return -1;
}
}  // namespace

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

int view_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::string record, html;
  if (const int rc = parse(args, "--out", kViewUsage, record, html, out, err); rc >= 0) return rc;
  if (html.empty()) html = default_html_path(record);
  try {
    write_view(record, html);
  } catch (const ontology::InputError& e) {
    err << e.what() << "\n";
    return 2;
  } catch (const nlohmann::json::exception& e) {  // a shape the record check missed: still an error, not a crash
    err << record << ": error: not a usable run record: " << e.what() << "\n";
    return 2;
  }
  out << "viewer written to " << html << " (open it in a browser; it needs no network)\n";
  return 0;
}

int plot_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::string record, dir;
  if (const int rc = parse(args, "--out-dir", kPlotUsage, record, dir, out, err); rc >= 0) return rc;
  const std::filesystem::path path(record);
  if (dir.empty()) dir = path.has_parent_path() ? path.parent_path().string() : ".";
  try {
    for (const auto& file : write_plots(read_record(record), dir, path.stem().string()))
      out << "plot written to " << file << "\n";
  } catch (const ontology::InputError& e) {
    err << e.what() << "\n";
    return 2;
  } catch (const nlohmann::json::exception& e) {  // a shape the record check missed: still an error, not a crash
    err << record << ": error: not a usable run record: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace ezs::viewer
