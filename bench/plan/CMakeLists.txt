# `bench/plan/run.sh` builds and runs this.
add_executable(btgc_bench_plan bench_plan.cpp)
target_link_libraries(btgc_bench_plan PRIVATE btgc_plan btgc_plan_testing btgc_check)
target_compile_definitions(btgc_bench_plan PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
