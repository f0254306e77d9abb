find_package(Eigen3 REQUIRED CONFIG)
find_package(urdfdom REQUIRED CONFIG)

# Kinematics, IK and trajectories: pure Eigen + urdfdom, no simulation.
add_library(btgc_arm_kinematics STATIC kinematic_chain.cpp ik.cpp trajectory.cpp
                                       motion_planner.cpp)
target_include_directories(btgc_arm_kinematics PUBLIC ${BTGC_SOURCE_ROOT})
target_link_libraries(btgc_arm_kinematics PUBLIC Eigen3::Eigen PRIVATE urdfdom::urdfdom_model)

add_executable(btgc_arm_test kinematic_chain_test.cpp ik_test.cpp trajectory_test.cpp
                             motion_planner_test.cpp
                             test_robots.cpp test_main.cpp)
target_link_libraries(btgc_arm_test PRIVATE btgc_arm_kinematics urdfdom::urdfdom_model
                                            doctest::doctest)
target_compile_definitions(btgc_arm_test PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
doctest_discover_tests(btgc_arm_test)
