# The formatter (btgc fmt, the language server's formatting): whitespace between tokens only.
add_library(btgc_fmt STATIC fmt.cpp diff.cpp)
target_link_libraries(btgc_fmt PUBLIC btgc_diagnostics btgc_base PRIVATE btgc_parse)

# Unit tests, and idempotence and meaning preservation over every .btg file of the repository.
add_executable(btgc_fmt_test fmt_test.cpp corpus_test.cpp)
target_link_libraries(btgc_fmt_test PRIVATE btgc_fmt btgc_parse btgc_check doctest::doctest)
target_compile_definitions(btgc_fmt_test PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
doctest_discover_tests(btgc_fmt_test TEST_PREFIX "fmt: ")
