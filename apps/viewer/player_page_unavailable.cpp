// The player page of a build that had no npm/node (apps/viewer/CMakeLists.txt).
#include "player_page.hpp"

namespace hamilton::viewer {

bool player_available() { return false; }
std::string player_page_before_data() { return {}; }
std::string player_page_after_data() { return {}; }
const char* player_unavailable_reason() {
  return "this multibody-sim was built without the 3-D player: npm and node were not found when "
         "it was configured (scripts/setup.sh installs them; then reconfigure and rebuild)";
}

}  // namespace hamilton::viewer
