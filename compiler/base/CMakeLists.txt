add_library(btgc_base STATIC source.cpp symbol.cpp edit_distance.cpp file_system.cpp atomic_file.cpp)
target_include_directories(btgc_base PUBLIC ${BTGC_SOURCE_ROOT})

add_executable(btgc_base_test base_test.cpp atomic_file_test.cpp)
target_link_libraries(btgc_base_test PRIVATE btgc_base doctest::doctest)
doctest_discover_tests(btgc_base_test)
