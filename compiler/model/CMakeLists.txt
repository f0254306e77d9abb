add_library(btgc_model STATIC domain.cpp dump.cpp)
target_link_libraries(btgc_model PUBLIC btgc_base)

add_executable(btgc_model_test model_test_main.cpp domain_test.cpp dump_test.cpp)
target_link_libraries(btgc_model_test PRIVATE btgc_model doctest::doctest)
doctest_discover_tests(btgc_model_test)
