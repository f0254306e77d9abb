# Emitters: BT.CPP v4 XML, DOT, JSON, text, PDDL, planning contexts.
find_package(nlohmann_json 3 REQUIRED CONFIG)
add_library(btgc_emit STATIC leaf_text.cpp btcpp_xml.cpp dot.cpp json.cpp text.cpp pddl.cpp context.cpp)
target_link_libraries(btgc_emit PUBLIC btgc_plan btgc_model PRIVATE nlohmann_json::nlohmann_json)

add_executable(btgc_emit_test emit_test_main.cpp leaf_text_test.cpp btcpp_xml_test.cpp dot_test.cpp
               json_test.cpp text_test.cpp pddl_test.cpp context_test.cpp)
target_link_libraries(btgc_emit_test PRIVATE btgc_emit btgc_plan_testing nlohmann_json::nlohmann_json
                      doctest::doctest)
doctest_discover_tests(btgc_emit_test)
# The .btg printer of the grounding engine (compiler/ground's outputs).
target_sources(btgc_emit PRIVATE btg_source.cpp)
target_sources(btgc_emit_test PRIVATE btg_source_test.cpp)
