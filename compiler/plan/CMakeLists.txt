# The planner: grounding into a symbolic task, analysis (h² mutexes, relaxed costs), regression
# search, tree construction and planning contexts. Needs only the Domain model.
add_library(btgc_plan STATIC
  symbolic_task.cpp ground.cpp task_analysis.cpp subsumption_index.cpp search.cpp
  tree_builder.cpp context.cpp plan.cpp)
target_link_libraries(btgc_plan PUBLIC btgc_model)

# Domains built in code, shared by the tests and bench/plan.
add_library(btgc_plan_testing STATIC testing/domain_builder.cpp testing/benchmark_domains.cpp)
target_link_libraries(btgc_plan_testing PUBLIC btgc_model)

add_executable(btgc_plan_test
  plan_test_main.cpp symbolic_task_test.cpp ground_test.cpp task_analysis_test.cpp
  subsumption_index_test.cpp search_test.cpp tree_builder_test.cpp context_test.cpp plan_test.cpp
  property_test.cpp)
target_link_libraries(btgc_plan_test PRIVATE btgc_plan btgc_plan_testing btgc_bt doctest::doctest)
doctest_discover_tests(btgc_plan_test)
