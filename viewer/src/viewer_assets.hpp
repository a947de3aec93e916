// The page template and the bundled page script, compiled in (viewer/cmake/EmbedAssets.cmake writes them).
#pragma once

#include <cstddef>
#include <iterator>
#include <string_view>

namespace ezs::viewer::assets {

extern const std::string_view page[];
extern const std::size_t page_chunks;
extern const std::string_view script[];
extern const std::size_t script_chunks;

}  // namespace ezs::viewer::assets
