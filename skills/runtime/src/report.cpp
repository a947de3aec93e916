#include "ezskiros/runtime/report.hpp"

#include <nlohmann/json.hpp>

#include "ezskiros/ontology/diagnostics.hpp"

#include <algorithm>
#include <map>
#include <sstream>

namespace ezs::runtime {

bool Report::has_errors() const {
  return count(Severity::error) > 0;
}

std::size_t Report::count(Severity s) const {
  return static_cast<std::size_t>(
      std::count_if(problems.begin(), problems.end(), [&](const Problem& p) { return p.severity == s; }));
}

namespace {
std::vector<const Problem*> grouped(const Report& r) {
  std::vector<std::string> files;
  for (const auto& p : r.problems)
    if (std::find(files.begin(), files.end(), p.file) == files.end()) files.push_back(p.file);
  std::vector<const Problem*> out;
  for (const auto& f : files) {
    std::vector<const Problem*> in_file;
    for (const auto& p : r.problems)
      if (p.file == f) in_file.push_back(&p);
    std::stable_sort(in_file.begin(), in_file.end(),
                     [](const Problem* a, const Problem* b) { return a->line < b->line; });
    out.insert(out.end(), in_file.begin(), in_file.end());
  }
  return out;
}
}  // namespace

std::string format_text(const Report& r) {
  std::ostringstream out;
  std::string file = "\x01";
  for (const Problem* p : grouped(r)) {
    if (p->file != file) {
      file = p->file;
      out << (file.empty() ? "(no file)" : ontology::one_line(file)) << "\n";
    }
    out << "  "
        << (p->file.empty() ? std::string()
                            : ontology::one_line(p->file) + (p->line > 0 ? ":" + std::to_string(p->line) : "") + ": ")
        << (p->severity == Severity::error ? "error" : "warning") << ": " << ontology::one_line(p->message) << " ["
        << p->code << "]\n";
  }
  for (const auto& n : r.notes) out << "note: " << ontology::one_line(n) << "\n";
  out << r.count(Severity::error) << " error(s), " << r.count(Severity::warning) << " warning(s)\n";
  return out.str();
}

std::string format_json(const Report& r) {
  nlohmann::ordered_json j;
  j["errors"] = r.count(Severity::error);
  j["warnings"] = r.count(Severity::warning);
  j["problems"] = nlohmann::ordered_json::array();
  for (const Problem* p : grouped(r)) {
    nlohmann::ordered_json e;
    e["severity"] = p->severity == Severity::error ? "error" : "warning";
    e["code"] = p->code;
    e["file"] = p->file;
    e["line"] = p->line;
    e["message"] = p->message;
    j["problems"].push_back(e);
  }
  j["notes"] = r.notes;
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace ezs::runtime
