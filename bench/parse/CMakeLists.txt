# `bench/parse/run.sh` builds this, generates a ~50,000-line domain and runs it.
if(NOT TARGET btgc_check)
  return()
endif()
add_executable(btgc_bench_parse bench_parse.cpp)
target_link_libraries(btgc_bench_parse PRIVATE btgc_check btgc_parse)
target_compile_definitions(btgc_bench_parse PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
