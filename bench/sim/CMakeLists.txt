# Real-time factor of the simulated world (run with bench/sim/run.sh).
add_executable(btgc_sim_bench sim_bench.cpp)
target_link_libraries(btgc_sim_bench PRIVATE btgc_arm btgc_sim btgc_sim_testing)
