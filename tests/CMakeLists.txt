# Test infrastructure: the golden-file runner, the diagnostic coverage test, the hostile-input
# corpus and the check of every example. Unit tests of a library live next to it instead.
find_package(nlohmann_json 3 REQUIRED CONFIG)

# ---- the runner's own logic (no compiler needed)
add_library(btgc_test_support STATIC runner/golden_file.cpp runner/diagnostic_invariants.cpp)
target_include_directories(btgc_test_support PUBLIC ${BTGC_SOURCE_ROOT})
target_link_libraries(btgc_test_support PUBLIC btgc_diagnostics PRIVATE nlohmann_json::nlohmann_json)

add_executable(btgc_runner_test
    runner/test_main.cpp runner/golden_file_test.cpp runner/diagnostic_invariants_test.cpp)
target_link_libraries(btgc_runner_test PRIVATE btgc_test_support doctest::doctest)
doctest_discover_tests(btgc_runner_test TEST_PREFIX "runner: ")

# ---- every diagnostic kind has golden tests; docs/diagnostics.md matches the table
add_executable(btgc_coverage_test coverage/coverage_test.cpp)
target_link_libraries(btgc_coverage_test PRIVATE btgc_test_support doctest::doctest)
target_compile_definitions(btgc_coverage_test PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
doctest_discover_tests(btgc_coverage_test TEST_PREFIX "coverage: ")

# The rest runs the compiler, which needs the driver.
if(NOT TARGET btgc_driver)
  message(STATUS "tests: btgc_driver does not exist yet; golden and corpus tests are skipped")
  return()
endif()

# ---- golden tests: one ctest per file (tests/golden/update.sh rewrites their expectations)
add_executable(btgc_golden_test runner/golden_main.cpp)
target_link_libraries(btgc_golden_test PRIVATE btgc_test_support btgc_driver)
target_compile_definitions(btgc_golden_test PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")

file(GLOB_RECURSE golden_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/golden/*.btg")
foreach(file ${golden_files})
  if(file MATCHES "/fixtures/")
    continue()  # files that tests import, not tests
  endif()
  file(RELATIVE_PATH name "${CMAKE_CURRENT_SOURCE_DIR}/golden" "${file}")
  string(REGEX REPLACE "\\.btg$" "" name "${name}")
  add_test(NAME "golden: ${name}" COMMAND btgc_golden_test "${file}")
  set_tests_properties("golden: ${name}" PROPERTIES LABELS golden TIMEOUT 60)
endforeach()

# ---- hostile inputs: exit 0 or 1 and every diagnostic inside its file, whatever the input
add_executable(btgc_corpus_test corpus/corpus_test.cpp runner/test_main.cpp)
target_link_libraries(btgc_corpus_test PRIVATE btgc_test_support btgc_driver doctest::doctest)
target_compile_definitions(btgc_corpus_test PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
doctest_discover_tests(btgc_corpus_test TEST_PREFIX "corpus: " PROPERTIES TIMEOUT 300)

# ---- every file of examples/ and stdlib/std/ checks cleanly (listed when the test runs)
add_executable(btgc_examples_test examples/examples_test.cpp)
target_link_libraries(btgc_examples_test PRIVATE btgc_driver doctest::doctest)
target_compile_definitions(btgc_examples_test PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
doctest_discover_tests(btgc_examples_test TEST_PREFIX "examples: ")
