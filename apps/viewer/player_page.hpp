#pragma once
// The player page without a run's data: the HTML, style, three.js bundle and
// licences, split where html_player.cpp inserts the data block. Generated
// at build time from page/ by embed_assets.mjs (npm and node); a build
// without them has no page and says why.

#include <string>

namespace hamilton::viewer {

bool player_available();
std::string player_page_before_data();
std::string player_page_after_data();
// Why the page is missing ("" when it is there).
const char* player_unavailable_reason();

}  // namespace hamilton::viewer
