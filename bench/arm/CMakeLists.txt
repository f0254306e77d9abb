# IK speed and the wall time of one pick-and-place trial run through the policy runner
# (run with bench/arm/run.sh).
if(NOT TARGET btgc_arm OR NOT TARGET btgc_check)
  return()
endif()
find_package(urdfdom REQUIRED CONFIG)
add_executable(btgc_arm_bench arm_bench.cpp)
target_link_libraries(btgc_arm_bench PRIVATE btgc_arm btgc_check urdfdom::urdfdom_model)
target_compile_definitions(btgc_arm_bench PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
