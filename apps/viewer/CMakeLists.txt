# The 3-D player of `multibody-sim run --html` (docs/cli.md): the C++ side
# writes a run's data into a page whose HTML, style and script live in
# page/; embed_assets.mjs bundles page/player.js with three.js from npm
# (package.json, package-lock.json: `npm ci`, so the versions are pinned)
# and turns the page into a C++ source. Without npm and node the library
# builds without the page and `--html` says so.
option(HAMILTON_PLAYER "Build the 3-D player page (needs npm and node at build time)" ON)
find_program(HAMILTON_NPM npm)
find_program(HAMILTON_NODE node)

set(HAMILTON_VIEWER_NPM_DIR ${CMAKE_CURRENT_BINARY_DIR}/npm CACHE INTERNAL
  "node_modules of the player (three, esbuild, playwright-core for the browser test)")
set(page_cpp ${CMAKE_CURRENT_BINARY_DIR}/player_page.cpp)
if(HAMILTON_PLAYER AND HAMILTON_NPM AND HAMILTON_NODE)
  set(npm_stamp ${HAMILTON_VIEWER_NPM_DIR}/npm-ci.stamp)
  file(MAKE_DIRECTORY ${HAMILTON_VIEWER_NPM_DIR})
  add_custom_command(OUTPUT ${npm_stamp}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json
      ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${HAMILTON_VIEWER_NPM_DIR}
    COMMAND ${HAMILTON_NPM} ci --no-audit --no-fund --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${npm_stamp}
    WORKING_DIRECTORY ${HAMILTON_VIEWER_NPM_DIR}
    DEPENDS package.json package-lock.json
    COMMENT "npm ci: three.js for the 3-D player"
    VERBATIM)
  add_custom_command(OUTPUT ${page_cpp}
    COMMAND ${HAMILTON_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.mjs
      ${HAMILTON_VIEWER_NPM_DIR}/node_modules ${page_cpp}
    DEPENDS embed_assets.mjs page/player.html page/player.css page/player.js ${npm_stamp}
    COMMENT "Bundling the 3-D player page"
    VERBATIM)
  set(HAMILTON_PLAYER_PAGE ON CACHE INTERNAL "the player page is built")
else()
  message(WARNING "npm or node not found (or HAMILTON_PLAYER=OFF): `multibody-sim run --html` "
    "will say it was built without the 3-D player, and the browser test is skipped. "
    "scripts/setup.sh installs nodejs and npm.")
  set(page_cpp player_page_unavailable.cpp)
  set(HAMILTON_PLAYER_PAGE OFF CACHE INTERNAL "the player page is built")
endif()

add_library(hamilton_viewer
  html_player.cpp
  default_visuals.cpp
  mesh_reader.cpp
  surface_mesh.cpp
  ${page_cpp}
)
target_include_directories(hamilton_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hamilton_viewer PUBLIC hamilton_api hamilton_model PRIVATE hamilton_build_flags)
find_package(assimp QUIET)
if(assimp_FOUND)
  target_link_libraries(hamilton_viewer PRIVATE assimp::assimp)
  target_compile_definitions(hamilton_viewer PRIVATE HAMILTON_HAVE_ASSIMP)
else()
  message(WARNING "assimp not found: the 3-D player draws mesh files as boxes "
    "(scripts/setup.sh installs libassimp-dev)")
endif()
