find_package(nlohmann_json 3 REQUIRED CONFIG)

add_library(btgc_diagnostics STATIC diagnostics.cpp render.cpp)
target_link_libraries(btgc_diagnostics PUBLIC btgc_base PRIVATE nlohmann_json::nlohmann_json)

add_executable(btgc_diagnostics_test render_test.cpp)
target_link_libraries(btgc_diagnostics_test PRIVATE btgc_diagnostics nlohmann_json::nlohmann_json
                      doctest::doctest)
doctest_discover_tests(btgc_diagnostics_test TEST_PREFIX "diagnostics: ")
