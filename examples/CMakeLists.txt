# Example programs: 01 runs a shipped scenario (twin of examples/01_paper_task.py); 02 runs the
# controller in a loop of its own, with the library API only.
foreach(name 01_paper_task 02_own_loop)
  add_executable(example_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cc)
  set_target_properties(example_${name} PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(example_${name} PRIVATE handy::core yaml-cpp)  # io headers include yaml-cpp
  target_compile_options(example_${name} PRIVATE ${HANDY_WARNINGS})
  # Default scenario paths resolve against the source tree, from any working directory.
  target_compile_definitions(example_${name} PRIVATE HANDY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

if(HANDY_BUILD_TESTS)
  # The examples run as tests: each must finish and print E's peak errors in single-digit mm
  # (the paper task gives 4-5 mm with H_p and H_r).
  add_test(NAME example_01_paper_task COMMAND example_01_paper_task)
  set_tests_properties(example_01_paper_task PROPERTIES
    PASS_REGULAR_EXPRESSION "peak \\|e\\| at E: x [0-9]\\.[0-9]+ mm, y [0-9]\\.[0-9]+ mm, z [0-9]\\.[0-9]+ mm")
  add_test(NAME example_02_own_loop COMMAND example_02_own_loop)
  set_tests_properties(example_02_own_loop PROPERTIES
    PASS_REGULAR_EXPRESSION "with H_r: peak \\|e\\| of E [0-9]\\.[0-9]+ mm")
endif()
