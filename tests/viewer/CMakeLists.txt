# Tests of the viewer page (docs/viewer.md, "Tests"), run by node's test runner:
#   viewer_colors  the page's colour map is docs/figures.md's (python/handy_plots/colors.py)
#   viewer_e2e     handy compare + handy view, then the page in Debian's headless Chromium
#                  (playwright-core drives /usr/bin/chromium; SwiftShader renders WebGL)
find_program(HANDY_CHROMIUM NAMES chromium chromium-browser)
add_test(NAME viewer_colors COMMAND ${HANDY_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/colors_test.mjs
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
if(HANDY_CHROMIUM AND EXISTS ${PROJECT_SOURCE_DIR}/viewer/node_modules/playwright-core/package.json)
  add_test(NAME viewer_e2e
           COMMAND ${HANDY_NODE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/replay_e2e_test.mjs
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(viewer_e2e PROPERTIES
    TIMEOUT 900
    ENVIRONMENT "HANDY_CLI=$<TARGET_FILE:handy_cli>;HANDY_CHROMIUM=${HANDY_CHROMIUM};HANDY_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}/output")
elseif(HANDY_REQUIRE_VIEWER)
  message(FATAL_ERROR "viewer tests: Chromium (apt-get install chromium) or playwright-core "
                      "(npm ci --prefix viewer) is missing")
else()
  message(STATUS "viewer tests: Chromium or playwright-core missing; viewer_e2e not registered")
endif()
