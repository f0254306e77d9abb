# `bench/plan/run.sh` builds and runs this. baseline/ is the previous search, frozen, for
# --baseline.
add_executable(btgc_bench_plan bench_plan.cpp baseline/search.cpp baseline/subsumption_index.cpp)
target_link_libraries(btgc_bench_plan PRIVATE btgc_plan btgc_plan_testing btgc_check)
target_compile_definitions(btgc_bench_plan PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
