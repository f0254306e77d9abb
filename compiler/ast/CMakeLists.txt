add_library(btgc_ast STATIC ast.cpp)
target_link_libraries(btgc_ast PUBLIC btgc_base)

add_executable(btgc_ast_test ast_test.cpp)
target_link_libraries(btgc_ast_test PRIVATE btgc_ast doctest::doctest)
doctest_discover_tests(btgc_ast_test)
