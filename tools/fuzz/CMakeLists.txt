# The case reader under fuzzing: one entry (case_entry.cpp) for libFuzzer (the `fuzz` preset,
# clang; tools/fuzz/run.sh) and for the fixed-seed mutation driver that ctest runs on any compiler.
add_library(cloglb_fuzz_entry STATIC case_entry.cpp)
target_link_libraries(cloglb_fuzz_entry PUBLIC cloglb_app PRIVATE cloglb_warnings)

add_executable(mutation_driver mutation_driver.cpp)
target_link_libraries(mutation_driver PRIVATE cloglb_fuzz_entry cloglb_warnings)

if(CLOGLB_FUZZ)
  add_executable(fuzz_case_reader libfuzzer_main.cpp)
  target_link_libraries(fuzz_case_reader PRIVATE cloglb_fuzz_entry cloglb_warnings)
  target_link_options(fuzz_case_reader PRIVATE -fsanitize=fuzzer)
endif()

if(CLOGLB_BUILD_TESTS)
  # the short form: 3000 mutants, within about a minute on one core (budget stated in README)
  add_test(NAME fuzz.case_reader_short
           COMMAND mutation_driver --inputs 3000 --save ${CMAKE_CURRENT_BINARY_DIR}/defects
                   ${PROJECT_SOURCE_DIR}/cases ${PROJECT_SOURCE_DIR}/tests/app/bad_cases
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fuzz.case_reader_short PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION " 0 defects")
endif()
