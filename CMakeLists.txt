cmake_minimum_required(VERSION 3.21)
project(handy VERSION 0.1.0 LANGUAGES CXX)

# handy: model-based kinematic guidance (the Handy matrix) for underactuated AUVs.
# Targets: handy::core (library), handy (CLI), tests, benchmarks, Python module; install rules
# and the Debian package in cmake/Install.cmake (docs/install.md).

option(HANDY_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(HANDY_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(HANDY_BUILD_PYTHON "Build the pybind11 module" ${PROJECT_IS_TOP_LEVEL})
option(HANDY_BUILD_EXAMPLES "Build the example programs" ${PROJECT_IS_TOP_LEVEL})
option(HANDY_INSTALL "Generate the install rules and the CPack package" ${PROJECT_IS_TOP_LEVEL})
option(HANDY_WERROR "Treat warnings as errors" OFF)
option(HANDY_ASSERTS "Keep assertions (Eigen size checks) on in optimised builds" OFF)
option(HANDY_REQUIRE_VIEWER "Fail when the viewer page or its browser tests cannot be built (CI)" OFF)
option(HANDY_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer \
(plus float-cast-overflow, which -fsanitize=undefined leaves out in GCC); scripts/sanitize.sh" OFF)
option(HANDY_SANITIZE_UNDEFINED "Build everything with UndefinedBehaviorSanitizer and \
float-cast-overflow only, no ASan: the fuzz campaigns' fast build (scripts/fuzz.sh)" OFF)
option(HANDY_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (clang only; scripts/fuzz.sh)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# ccache, when installed, for repeated local builds (CI builds once and does not need it).
find_program(HANDY_CCACHE ccache)
if(HANDY_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${HANDY_CCACHE})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(ZLIB REQUIRED)  # handy view compresses the replay data (src/io/replay.cc)
# Boost, header-only: Boost.Math (Gauss-Legendre quadrature and TOMS 748 root finding of the
# eased turns) and Boost.Random (the sensor noise; public: include/handy/sim/sensors.h).
find_package(Boost 1.71 REQUIRED)
include(GNUInstallDirs)
# Install rules without a COMPONENT (e.g. viewer/'s) belong to the runtime package (docs/install.md).
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME runtime)
# NLopt (Debian: libnlopt-cxx-dev, installed by scripts/setup.sh), optional: the refinement of
# the tracking point (io/tracking_point_design.h) needs it; without it the rest builds and the
# refinement says what is missing.
find_package(NLopt CONFIG QUIET)
find_path(HANDY_NLOPT_HPP nlopt.hpp)
if(NLopt_FOUND AND HANDY_NLOPT_HPP)
  message(STATUS "handy: NLopt ${NLOPT_VERSION} found: tracking-point refinement on")
  set(HANDY_HAVE_NLOPT ON)
else()
  message(STATUS "handy: NLopt not found (Debian: libnlopt-cxx-dev): tracking-point refinement off")
  set(HANDY_HAVE_NLOPT OFF)
endif()

if(HANDY_ASSERTS)
  add_compile_options(-UNDEBUG)
endif()

# Sanitizers: every target (library, CLI, tests, fuzzers) instrumented the same way, any report
# fatal (-fno-sanitize-recover), so a report fails the test or the fuzz run that triggered it.
# HANDY_SANITIZED lets the allocation-counting tests skip themselves (their malloc interposer
# cannot coexist with ASan's allocator).
if(HANDY_SANITIZE)
  set(HANDY_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${HANDY_SANITIZER_FLAGS})
  add_link_options(${HANDY_SANITIZER_FLAGS})
  add_compile_definitions(HANDY_SANITIZED=1)
elseif(HANDY_SANITIZE_UNDEFINED)
  # Without ASan a fuzz target runs 3 to 5 times as many inputs a second; the campaign's corpus
  # is then replayed under the ASan build (scripts/fuzz.sh), so memory errors are still checked
  # on every input that reached new code.
  set(HANDY_SANITIZER_FLAGS -fsanitize=undefined,float-cast-overflow -fno-sanitize-recover=all)
  add_compile_options(${HANDY_SANITIZER_FLAGS})
  add_link_options(${HANDY_SANITIZER_FLAGS})
endif()
if(HANDY_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HANDY_BUILD_FUZZERS needs clang (libFuzzer): configure with "
      "-DCMAKE_CXX_COMPILER=clang++, as scripts/fuzz.sh does")
  endif()
  # Coverage feedback from the library's code too, not only from the fuzz targets' own.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

set(HANDY_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 false positives in inlined std::string code at -O3 (PR 105651, PR 105329).
  list(APPEND HANDY_WARNINGS -Wno-restrict -Wno-stringop-overflow)
endif()
if(HANDY_WERROR)
  list(APPEND HANDY_WARNINGS -Werror)
endif()

# Library: every .cc under src/ (one folder per module, mirrored in include/handy/).
file(GLOB_RECURSE HANDY_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cc)
add_library(handy_core STATIC ${HANDY_SOURCES})
add_library(handy::core ALIAS handy_core)
set_target_properties(handy_core PROPERTIES EXPORT_NAME core)  # handy::core when installed
# handy/common/version.h (handy::kVersion) is generated from cmake/version.h.in.
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in
               ${PROJECT_BINARY_DIR}/include/handy/common/version.h @ONLY)
target_include_directories(handy_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# yaml-cpp and Boost are public: include/handy/io/yaml_reader.h and include/handy/sim/sensors.h
# include them.
target_link_libraries(handy_core PUBLIC Eigen3::Eigen yaml-cpp Boost::headers
                      PRIVATE fmt::fmt nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_compile_options(handy_core PRIVATE ${HANDY_WARNINGS})
target_compile_features(handy_core PUBLIC cxx_std_20)
if(HANDY_HAVE_NLOPT)
  target_link_libraries(handy_core PRIVATE ${NLOPT_LIBRARIES})
  target_compile_definitions(handy_core PRIVATE HANDY_HAVE_NLOPT)
endif()

# Command-line program.
file(GLOB HANDY_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/*.cc)
add_executable(handy_cli ${HANDY_APP_SOURCES})
set_target_properties(handy_cli PROPERTIES OUTPUT_NAME handy)
target_link_libraries(handy_cli PRIVATE handy::core CLI11::CLI11 fmt::fmt yaml-cpp nlohmann_json::nlohmann_json)
target_compile_options(handy_cli PRIVATE ${HANDY_WARNINGS})
target_include_directories(handy_cli PRIVATE ${PROJECT_SOURCE_DIR})  # app/mpi/ includes "app/..."
# The installed handy finds its data (vehicles/, scenarios/, studies/, scripts/) at this path
# relative to its own folder: ../share/handy in the default layout (app/command.cc, DataFolders).
file(RELATIVE_PATH HANDY_DATA_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/handy)
target_compile_definitions(handy_cli PRIVATE HANDY_DATA_FROM_BIN="${HANDY_DATA_FROM_BIN}")
# MPI (Debian: libopenmpi-dev, openmpi-bin; scripts/setup.sh installs them), optional: with it
# `mpirun -n N handy sweep` hands the runs out over the ranks (app/mpi/sweep_mpi.cc); without it
# the CLI builds and a handy started by mpirun as several processes refuses to run.
option(HANDY_MPI "Build the MPI runner of handy sweep when MPI is found" ON)
if(HANDY_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(MPI_CXX_FOUND)
  message(STATUS "handy: MPI ${MPI_CXX_VERSION} found: mpirun -n N handy sweep on")
  target_sources(handy_cli PRIVATE ${PROJECT_SOURCE_DIR}/app/mpi/sweep_mpi.cc)
  target_link_libraries(handy_cli PRIVATE MPI::MPI_CXX)
  set(HANDY_HAVE_MPI ON)
else()
  message(STATUS "handy: MPI not found (Debian: libopenmpi-dev): handy sweep without mpirun")
  target_sources(handy_cli PRIVATE ${PROJECT_SOURCE_DIR}/app/mpi/sweep_no_mpi.cc)
  set(HANDY_HAVE_MPI OFF)
endif()

# The page of `handy view` (needs Node.js; optional).
add_subdirectory(viewer)

if(HANDY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HANDY_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(HANDY_BUILD_PYTHON AND EXISTS ${PROJECT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
if(HANDY_BUILD_EXAMPLES AND EXISTS ${PROJECT_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()
if(HANDY_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(HANDY_INSTALL)
  include(${PROJECT_SOURCE_DIR}/cmake/Install.cmake)
endif()
