# `bench/ground/run.sh` builds and runs this: the paper's Tables 1, 2 and 3.
if(NOT TARGET btgc_trial)
  return()
endif()
add_executable(btgc_bench_ground ground_bench.cpp)
target_link_libraries(btgc_bench_ground PRIVATE btgc_ground btgc_ground_testing btgc_trial btgc_check)
target_compile_definitions(btgc_bench_ground PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
