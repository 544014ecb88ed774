# The page of `handy view` (docs/viewer.md): viewer/build.mjs bundles viewer/src (three.js,
# uPlot, our code) with esbuild into BUILD/viewer/handy-viewer.html, which the handy program
# finds beside itself (build tree) or in PREFIX/share/handy/viewer (installed). Built when
# Node.js and the npm packages are present (`npm ci --prefix viewer`, run by scripts/setup.sh);
# without them everything else builds and `handy view` says what is missing.
find_program(HANDY_NODE NAMES node nodejs)
set(HANDY_VIEWER_PAGE ${CMAKE_BINARY_DIR}/viewer/handy-viewer.html)
set(_modules ${CMAKE_CURRENT_SOURCE_DIR}/node_modules)
if(HANDY_NODE AND EXISTS ${_modules}/esbuild/package.json AND EXISTS ${_modules}/three/package.json
   AND EXISTS ${_modules}/uplot/package.json)
  file(GLOB HANDY_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
  add_custom_command(
    OUTPUT ${HANDY_VIEWER_PAGE}
    COMMAND ${HANDY_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${HANDY_VIEWER_PAGE}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${HANDY_VIEWER_SOURCES}
            ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Bundling the viewer page (esbuild): viewer/handy-viewer.html"
    VERBATIM)
  add_custom_target(handy_viewer ALL DEPENDS ${HANDY_VIEWER_PAGE})
  include(GNUInstallDirs)
  install(FILES ${HANDY_VIEWER_PAGE} DESTINATION ${CMAKE_INSTALL_DATADIR}/handy/viewer)
  set(HANDY_VIEWER_BUILT ON PARENT_SCOPE)
  set(HANDY_NODE ${HANDY_NODE} PARENT_SCOPE)
  message(STATUS "handy view: the viewer page is built with ${HANDY_NODE}")
else()
  set(_why "Node.js (node) not found")
  if(HANDY_NODE)
    set(_why "the npm packages are missing (run 'npm ci --prefix viewer')")
  endif()
  if(HANDY_REQUIRE_VIEWER)
    message(FATAL_ERROR "handy view: cannot build the viewer page: ${_why}")
  endif()
  message(STATUS "handy view: the viewer page is not built: ${_why}; handy view will say so")
  set(HANDY_VIEWER_BUILT OFF PARENT_SCOPE)
endif()
