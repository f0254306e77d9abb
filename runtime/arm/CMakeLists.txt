find_package(Eigen3 REQUIRED CONFIG)
find_package(urdfdom REQUIRED CONFIG)

# Kinematics, IK and trajectories: pure Eigen + urdfdom, no simulation.
add_library(btgc_arm_kinematics STATIC
  kinematic_chain.cpp ik.cpp trajectory.cpp motion_planner.cpp)
target_include_directories(btgc_arm_kinematics PUBLIC ${BTGC_SOURCE_ROOT})
target_link_libraries(btgc_arm_kinematics PUBLIC Eigen3::Eigen PRIVATE urdfdom::urdfdom_model)

set(arm_tests kinematic_chain_test.cpp ik_test.cpp trajectory_test.cpp motion_planner_test.cpp)
set(arm_test_libs btgc_arm_kinematics)

# The primitives and the policy runner act on the simulated world.
if(TARGET btgc_sim)
  add_library(btgc_arm STATIC
    arm_run_context.cpp keypoints.cpp primitive.cpp motion_primitives.cpp fixture_primitives.cpp
    base_primitives.cpp
    dual_arm_primitives.cpp policy_runner.cpp collision_watch.cpp)
  target_link_libraries(btgc_arm PUBLIC btgc_arm_kinematics btgc_sim btgc_model
                                 PRIVATE urdfdom::urdfdom_model)
  list(APPEND arm_tests keypoints_test.cpp motion_primitives_test.cpp primitive_test.cpp
                        arm_run_context_test.cpp collision_watch_test.cpp)
  list(APPEND arm_test_libs btgc_arm)
  list(APPEND arm_tests base_primitives_test.cpp)
  # Scenes are built in code with the simulation's own test helper (runtime/sim/test_scenes.h);
  # compiled here when runtime/sim does not publish it as a library.
  if(TARGET btgc_sim_testing)
    list(APPEND arm_test_libs btgc_sim_testing)
  else()
    list(APPEND arm_tests ${BTGC_SOURCE_ROOT}/runtime/sim/test_scenes.cpp)
  endif()
  # The end-to-end policy tests read the std templates and scenes through the checker.
  if(TARGET btgc_check)
    list(APPEND arm_tests policy_runner_test.cpp fixture_primitives_test.cpp
                          dual_arm_primitives_test.cpp pour_test.cpp policy_world.cpp)
    list(APPEND arm_test_libs btgc_check)
  endif()
endif()

add_executable(btgc_arm_test test_main.cpp test_robots.cpp ${arm_tests})
target_link_libraries(btgc_arm_test PRIVATE ${arm_test_libs} urdfdom::urdfdom_model
                                            doctest::doctest)
target_compile_definitions(btgc_arm_test PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
doctest_discover_tests(btgc_arm_test TEST_PREFIX "arm: ")
