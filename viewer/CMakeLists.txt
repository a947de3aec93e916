# The replay viewer (`ezskiros view`) and the record plots (`ezskiros plot`). The page's script (three.js
# included) is bundled at build time with esbuild from the npm registry (web/package-lock.json pins both) and
# compiled into the library, so a written HTML file needs no network and the binary needs no data files.
set(EZS_HAVE_VIEWER OFF PARENT_SCOPE)
if(NOT EZS_BUILD_VIEWER)
  return()
endif()
find_program(EZS_NPM npm)
find_program(EZS_NODE node)
if(NOT EZS_NPM OR NOT EZS_NODE)
  message(WARNING "ezskiros: npm/node not found: building without the viewer (`ezskiros view` will say so). "
                  "scripts/install-deps.sh installs them.")
  return()
endif()
set(EZS_HAVE_VIEWER ON PARENT_SCOPE)

set(web ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(out ${CMAKE_CURRENT_BINARY_DIR}/web)
file(GLOB viewer_sources CONFIGURE_DEPENDS ${web}/src/*.js)

# npm ci into the build tree (the source tree stays clean); --ignore-scripts: esbuild's binary comes from its
# platform package, nothing needs to run at install.
add_custom_command(
  OUTPUT ${out}/node_modules/.package-lock.json
  COMMAND ${CMAKE_COMMAND} -E make_directory ${out}
  COMMAND ${CMAKE_COMMAND} -E copy ${web}/package.json ${web}/package-lock.json ${out}
  COMMAND ${EZS_NPM} ci --prefix ${out} --no-audit --no-fund --ignore-scripts --loglevel=error
  DEPENDS ${web}/package.json ${web}/package-lock.json
  COMMENT "viewer: npm ci (three.js, esbuild)"
  VERBATIM)
add_custom_command(
  OUTPUT ${out}/viewer.js
  COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${out}/node_modules
          ${EZS_NODE} ${out}/node_modules/esbuild/bin/esbuild ${web}/src/main.js --bundle --format=iife --minify
          --target=es2020 --log-level=warning --outfile=${out}/viewer.js
  DEPENDS ${out}/node_modules/.package-lock.json ${viewer_sources}
  COMMENT "viewer: bundling the page script"
  VERBATIM)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DPAGE=${web}/page.html -DSCRIPT=${out}/viewer.js
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedAssets.cmake
  DEPENDS ${web}/page.html ${out}/viewer.js ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedAssets.cmake
  COMMENT "viewer: embedding the page"
  VERBATIM)

add_library(ezskiros_viewer STATIC src/record_file.cpp src/html_page.cpp src/plots.cpp src/view_command.cpp
                                   ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp)
target_include_directories(ezskiros_viewer PUBLIC include PRIVATE src)
find_package(nlohmann_json REQUIRED)
target_link_libraries(ezskiros_viewer PUBLIC ezskiros_ontology PRIVATE nlohmann_json::nlohmann_json)
ezskiros_warnings(ezskiros_viewer)
