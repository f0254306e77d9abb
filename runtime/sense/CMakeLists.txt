# Senses and realizers over the simulated world, and the physical BT backend.
find_package(nlohmann_json 3 REQUIRED CONFIG)

add_library(btgc_sense STATIC sense.cpp geometry.cpp standard_senses.cpp standard_realizers.cpp
                              household_senses.cpp
                              realize.cpp physical_backend.cpp)
target_link_libraries(btgc_sense PUBLIC btgc_sim btgc_arm btgc_bt btgc_model btgc_diagnostics
                                 PRIVATE nlohmann_json::nlohmann_json)

if(TARGET btgc_check)
  # The tests load the real examples through the front end.
  add_executable(btgc_sense_test sense_test_main.cpp test_worlds.cpp sense_test.cpp
                                 standard_senses_test.cpp realize_test.cpp
                                 physical_backend_test.cpp planned_run_test.cpp
                                 household_senses_test.cpp bin_test.cpp
                                 tabletop_failures_test.cpp
                                 mobile_reach_test.cpp)
  target_link_libraries(btgc_sense_test PRIVATE btgc_sense btgc_check btgc_plan doctest::doctest)
  target_compile_definitions(btgc_sense_test PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
  doctest_discover_tests(btgc_sense_test TEST_PREFIX "sense: ")
endif()
