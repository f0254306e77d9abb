# The simulation-backed trial runner of the grounding engine (compiler/ground/trial.h).
if(NOT TARGET btgc_sense OR NOT TARGET btgc_ground)
  message(STATUS "runtime/trial: needs btgc_sense and btgc_ground; skipped")
  return()
endif()

add_library(btgc_trial STATIC sim_trial_runner.cpp)
target_link_libraries(btgc_trial PUBLIC btgc_ground btgc_sense btgc_arm btgc_sim btgc_model)

if(TARGET btgc_check)
  add_executable(btgc_trial_test trial_test_main.cpp sim_trial_runner_test.cpp)
  target_link_libraries(btgc_trial_test PRIVATE btgc_trial btgc_ground_test_util
                                                doctest::doctest)
  target_compile_definitions(btgc_trial_test PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
  doctest_discover_tests(btgc_trial_test TEST_PREFIX "trial: ")
endif()
