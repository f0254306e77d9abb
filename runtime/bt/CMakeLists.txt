find_package(nlohmann_json 3 REQUIRED CONFIG)

# The BT executor. It needs only the plain tree data of compiler/model (headers), not the checker.
add_library(btgc_bt STATIC nodes.cpp tree.cpp tick_loop.cpp symbolic_backend.cpp trace.cpp)
target_link_libraries(btgc_bt PUBLIC btgc_model nlohmann_json::nlohmann_json)

# Reading BT.CPP XML back (btgc run --tree) uses the simulation's small XML scanner.
add_library(btgc_bt_xml STATIC xml_tree.cpp)
target_link_libraries(btgc_bt_xml PUBLIC btgc_model btgc_diagnostics PRIVATE btgc_sim)

add_executable(btgc_bt_test bt_test_main.cpp nodes_test.cpp tree_test.cpp tick_loop_test.cpp
               symbolic_backend_test.cpp trace_test.cpp xml_tree_test.cpp)
target_link_libraries(btgc_bt_test PRIVATE btgc_bt btgc_bt_xml doctest::doctest)
doctest_discover_tests(btgc_bt_test)
