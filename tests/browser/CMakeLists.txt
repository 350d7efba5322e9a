# The 3-D player in a real browser: run_player_test.sh writes pages with
# multibody-sim and player_test.mjs checks them in headless Chromium
# (playwright-core from the player's npm install). Skipped, saying why,
# without the player page (no npm at build time) or without Chromium.
if(NOT HAMILTON_PLAYER_PAGE)
  add_test(NAME browser_player COMMAND ${CMAKE_COMMAND} -E echo
    "SKIPPED: multibody-sim was built without the 3-D player page (npm and node missing)")
  set_tests_properties(browser_player PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED")
  return()
endif()
add_test(NAME browser_player
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_player_test.sh $<TARGET_FILE:multibody-sim>
    ${PROJECT_SOURCE_DIR}/models ${HAMILTON_VIEWER_NPM_DIR}/node_modules
    ${CMAKE_CURRENT_BINARY_DIR}/pages)
set_tests_properties(browser_player PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS browser)
