// The replay page: the embedded template with the title, the record and the bundled script put in.
#pragma once

#include <string>
#include <string_view>

namespace ezs::viewer {

/// The page for a record's JSON text. The record goes into a <script type="application/json"> element with
/// every '<' written as \u003c, so no text in it can end the element or open a comment.
std::string render_page(std::string_view record_json, std::string_view title);

}  // namespace ezs::viewer
