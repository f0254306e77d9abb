# The grounding engine (CABTO): proposal, policy sampling, refinement. Free of physics: trials go
# through the TrialRunner interface (runtime/trial has the Simbody one).
if(NOT TARGET btgc_plan)
  message(STATUS "compiler/ground: btgc_plan does not exist yet; skipped")
  return()
endif()
find_package(nlohmann_json 3 REQUIRED)

add_library(btgc_ground STATIC
  state.cpp schema.cpp evidence.cpp induce.cpp consistency.cpp contrast.cpp policy_sampler.cpp
  system_file.cpp
  trial_pool.cpp
  grounding_context.cpp start_states.cpp planned_states.cpp extension.cpp verifier.cpp refiner.cpp completeness.cpp
  contextual_proposer.cpp contextual_relaxation.cpp evidence_model.cpp
  llm_client.cpp llm_proposer.cpp cache.cpp ground.cpp report.cpp)
# Debian's cpp-httplib is compiled (libcpp-httplib.so, with OpenSSL): its pkg-config file carries
# the -DCPPHTTPLIB_*_SUPPORT flags the header's class layouts depend on. See docs/decisions/009.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(btgc_ground PUBLIC btgc_plan btgc_emit btgc_ast btgc_model Threads::Threads
                                  PRIVATE btgc_check nlohmann_json::nlohmann_json
                                          PkgConfig::HTTPLIB)

# The symbolic fake world for tests and fast benchmarks.
add_library(btgc_ground_testing STATIC testing/fake_trial_runner.cpp testing/tabletop_world.cpp
                                       testing/tabletop_policies.cpp)
target_link_libraries(btgc_ground_testing PUBLIC btgc_ground)

if(TARGET btgc_check)
  # Domains from .btg text through the real front end, for this folder's and runtime/trial's tests.
  add_library(btgc_ground_test_util STATIC testing/ground_test_util.cpp)
  target_link_libraries(btgc_ground_test_util PUBLIC btgc_check btgc_model)
  target_compile_definitions(btgc_ground_test_util PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")

  add_executable(btgc_ground_test ground_test_main.cpp
    ground_test.cpp planned_states_test.cpp refiner_test.cpp llm_proposer_test.cpp)
  target_link_libraries(btgc_ground_test PRIVATE btgc_ground btgc_ground_testing
                                                 btgc_ground_test_util nlohmann_json::nlohmann_json
                                                 PkgConfig::HTTPLIB doctest::doctest)
  target_compile_definitions(btgc_ground_test PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
  doctest_discover_tests(btgc_ground_test TEST_PREFIX "ground: ")
endif()
