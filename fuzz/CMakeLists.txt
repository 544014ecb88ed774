# libFuzzer targets (clang, HANDY_BUILD_FUZZERS=ON): one executable per fuzz/*_fuzzer.cc, its
# seed corpus in fuzz/corpus/<name>/ and the shared dictionary fuzz/handy.dict. scripts/fuzz.sh
# runs a campaign; CI (scripts/test.sh -> scripts/fuzz.sh --ci) replays every corpus and fuzzes
# each target for a few seconds.
file(GLOB HANDY_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzzer.cc)
foreach(src ${HANDY_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE handy::core yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
  target_compile_options(${name} PRIVATE ${HANDY_WARNINGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE HANDY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
