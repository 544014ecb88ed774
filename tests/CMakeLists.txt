# One GoogleTest executable per tests/**/*_test.cc, registered with CTest.
# Tests are built with assertions on (no NDEBUG) so that Eigen's size checks fire.
find_package(GTest REQUIRED)
file(GLOB_RECURSE HANDY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
file(GLOB_RECURSE HANDY_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/testing/*.cc)
add_library(handy_testing STATIC ${HANDY_TEST_SUPPORT} ${CMAKE_CURRENT_SOURCE_DIR}/testing/empty.cc)
target_include_directories(handy_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src
  ${PROJECT_SOURCE_DIR})  # app/*.h for the tests of the CLI's helpers (tests/app/)
target_link_libraries(handy_testing PUBLIC handy::core GTest::gtest yaml-cpp fmt::fmt nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_compile_definitions(handy_testing PUBLIC HANDY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HANDY_CLI="$<TARGET_FILE:handy_cli>")
# The MPI tests (tests/app/sweep_mpi_test.cc) run mpirun when the CLI has the MPI runner.
if(HANDY_HAVE_MPI)
  target_compile_definitions(handy_testing PUBLIC HANDY_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
# GoogleTest and Eigen dominate the compile time of every test: precompile them once and reuse
# the header in every test executable (they all share the same flags).
set(HANDY_TEST_PCH <gtest/gtest.h> <Eigen/Dense> <cmath> <memory> <string> <vector>)
set(HANDY_TEST_PCH_OWNER "")
foreach(src ${HANDY_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE handy_testing GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${HANDY_WARNINGS})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 also flags std::string concatenations inlined into test bodies at -O3
    # ("__builtin_memcpy pointer overflow between offset [2, ...]" in char_traits.h, PR 105651):
    # a false positive, silenced in the tests only so HANDY_WERROR=ON builds them.
    target_compile_options(${name} PRIVATE -Wno-array-bounds)
  endif()
  if(HANDY_TEST_PCH_OWNER STREQUAL "")
    target_precompile_headers(${name} PRIVATE ${HANDY_TEST_PCH})
    set(HANDY_TEST_PCH_OWNER ${name})
  else()
    target_precompile_headers(${name} REUSE_FROM ${HANDY_TEST_PCH_OWNER})
  endif()
  add_dependencies(${name} handy_cli)
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

# The viewer's tests in a real headless browser (tests/viewer), when the viewer page is built.
if(HANDY_VIEWER_BUILT)
  add_subdirectory(viewer)
endif()

# Every reference points inside the repository, and every "X.md section N" exists in docs/.
add_test(NAME docs_references
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_references.py
                 ${PROJECT_SOURCE_DIR})

# The installed package (tests/package/, docs/install.md): an outside project against
# `cmake --install` into a temporary prefix, and the Debian packages from CPack. Not in a
# sanitizer build: its library is instrumented (an outside project would have to link the
# sanitizer runtimes), which is not what a user installs; the regular build runs them.
if(HANDY_INSTALL AND (HANDY_SANITIZE OR HANDY_SANITIZE_UNDEFINED))
  message(STATUS "handy: package_install and package_deb left out (a sanitizer build)")
elseif(HANDY_INSTALL)
  add_test(NAME package_install
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/install_test.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
  add_test(NAME package_deb
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/deb_test.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_VERSION})
  set_tests_properties(package_install package_deb PROPERTIES TIMEOUT 900)
endif()
