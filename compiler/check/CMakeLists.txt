add_library(btgc_check STATIC
    check.cpp load.cpp check_context.cpp declare.cpp vocabulary.cpp quantity.cpp
    policy_expr.cpp policies.cpp scene_properties.cpp scenes.cpp tasks.cpp actions.cpp
    lint.cpp lint_reachability.cpp)
target_link_libraries(btgc_check PUBLIC btgc_parse btgc_model btgc_diagnostics btgc_base)

add_executable(btgc_check_test
    check_test_main.cpp check_test.cpp load_test.cpp vocabulary_test.cpp quantity_test.cpp
    policies_test.cpp scenes_test.cpp tasks_test.cpp actions_test.cpp lint_test.cpp)
target_link_libraries(btgc_check_test PRIVATE btgc_check doctest::doctest)
target_compile_definitions(btgc_check_test PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
doctest_discover_tests(btgc_check_test)
