#include "html_page.hpp"

#include "viewer_assets.hpp"

namespace ezs::viewer {

namespace {
std::string joined(const std::string_view* chunks, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) out += chunks[i];
  return out;
}
std::string html_escaped(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}
std::string script_safe_json(std::string_view json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<')
      out += "\\u003c";  // '<' only occurs inside JSON strings, where the escape means the same
    else
      out += c;
  }
  return out;
}
}  // namespace

std::string render_page(std::string_view record_json, std::string_view title) {
  const std::string page = joined(assets::page, assets::page_chunks);
  const std::string title_text = html_escaped(title);
  const std::string record_text = script_safe_json(record_json);
  const std::string script = joined(assets::script, assets::script_chunks);
  // One pass over the template: what is put in is never searched for markers again.
  std::string out;
  out.reserve(page.size() + record_text.size() + script.size());
  std::size_t at = 0;
  while (true) {
    const std::size_t marker = page.find("@EZS_", at);
    if (marker == std::string::npos) break;
    const std::size_t end = page.find('@', marker + 1);
    const std::string_view name(page.data() + marker, end + 1 - marker);
    out.append(page, at, marker - at);
    if (name == "@EZS_TITLE@")
      out += title_text;
    else if (name == "@EZS_RECORD@")
      out += record_text;
    else if (name == "@EZS_SCRIPT@")
      out += script;
    else
      out += name;
    at = end + 1;
  }
  out.append(page, at, std::string::npos);
  return out;
}

}  // namespace ezs::viewer
