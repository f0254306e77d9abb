find_package(Eigen3 REQUIRED CONFIG)
find_package(Simbody 3.7 REQUIRED CONFIG)
find_package(urdfdom REQUIRED CONFIG)
find_package(console_bridge REQUIRED CONFIG)

# The physical world: URDF loading with diagnostics, the Simbody system built from a scene,
# contact, assisted grasping and the joint-space controller. Simbody stays behind world.h's pimpl.
add_library(btgc_sim STATIC
  xml_scan.cpp robot_model.cpp
  contact_force.cpp arm_controller.cpp grasp.cpp grip_force.cpp fixtures.cpp liquids.cpp
  world_build.cpp world.cpp mobile_base.cpp
  world_fixtures.cpp bins.cpp)
target_include_directories(btgc_sim PUBLIC ${BTGC_SOURCE_ROOT})
target_link_libraries(btgc_sim
  PUBLIC btgc_diagnostics btgc_model Eigen3::Eigen
  PRIVATE SimTKcommon SimTKmath SimTKsimbody urdfdom::urdfdom_model console_bridge::console_bridge)

# Scenes built in code and a planar Panda posture solver, shared by the tests and bench/sim.
add_library(btgc_sim_testing STATIC test_scenes.cpp)
target_link_libraries(btgc_sim_testing PUBLIC btgc_sim)
target_compile_definitions(btgc_sim_testing PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")

add_executable(btgc_sim_test
  test_main.cpp xml_scan_test.cpp robot_model_test.cpp contact_force_test.cpp
  arm_controller_test.cpp grasp_test.cpp world_test.cpp fixtures_test.cpp dual_arm_test.cpp
  liquids_test.cpp mobile_base_test.cpp)
target_link_libraries(btgc_sim_test PRIVATE btgc_sim btgc_sim_testing SimTKcommon SimTKmath
                                            SimTKsimbody urdfdom::urdfdom_model doctest::doctest)
doctest_discover_tests(btgc_sim_test TEST_PREFIX "sim/")
