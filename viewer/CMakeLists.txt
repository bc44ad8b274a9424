# The viewer's assets in ${ALLMIN_VIEWER_BUILD_DIR}: allmin-viewer.js (viewer/src and three.js
# from npm, bundled and minified by esbuild as one classic script, so that a page opened from
# file:// needs no module loading) and the page template viewer.html.
set(ALLMIN_ESBUILD "${CMAKE_CURRENT_SOURCE_DIR}/node_modules/.bin/esbuild")
if(NOT EXISTS "${ALLMIN_ESBUILD}" OR NOT EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/node_modules/three/package.json")
  message(FATAL_ERROR "viewer/node_modules is missing three.js or esbuild: run scripts/setup "
                      "(it runs 'npm ci' in viewer/)")
endif()
file(GLOB ALLMIN_VIEWER_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.js")
add_custom_command(
  OUTPUT "${ALLMIN_VIEWER_BUILD_DIR}/allmin-viewer.js"
  COMMAND "${ALLMIN_ESBUILD}" "${CMAKE_CURRENT_SOURCE_DIR}/src/main.js" --bundle --format=iife
          --minify --target=es2020 --log-level=warning
          "--outfile=${ALLMIN_VIEWER_BUILD_DIR}/allmin-viewer.js"
  DEPENDS ${ALLMIN_VIEWER_SOURCES} "${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json"
  COMMENT "Bundling the viewer script (esbuild)"
  VERBATIM)
add_custom_command(
  OUTPUT "${ALLMIN_VIEWER_BUILD_DIR}/viewer.html"
  COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/viewer.html"
          "${ALLMIN_VIEWER_BUILD_DIR}/viewer.html"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/viewer.html"
  VERBATIM)
add_custom_target(allmin_viewer ALL
  DEPENDS "${ALLMIN_VIEWER_BUILD_DIR}/allmin-viewer.js" "${ALLMIN_VIEWER_BUILD_DIR}/viewer.html")
