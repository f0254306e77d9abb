# The driver needs every phase it runs; until the checker exists there is nothing to drive.
if(NOT TARGET btgc_check)
  message(STATUS "compiler/driver: btgc_check does not exist yet; the btgc executable is skipped")
  return()
endif()

# CLI11 is compiled in driver.cpp only (~11 s); the subcommands never see it.
find_package(CLI11 REQUIRED CONFIG)

add_library(btgc_driver STATIC
    driver.cpp driver_context.cpp environment.cpp check_command.cpp lint_command.cpp
    plan_command.cpp export_command.cpp run_command.cpp)
target_link_libraries(btgc_driver
    PUBLIC btgc_diagnostics btgc_base
    PRIVATE btgc_check btgc_parse btgc_ast btgc_model btgc_plan btgc_emit btgc_bt CLI11::CLI11
            btgc_bt_xml btgc_sense btgc_sim)
target_compile_definitions(btgc_driver PRIVATE
    BTGC_VERSION="${PROJECT_VERSION}"
    BTGC_SOURCE_STDLIB="${BTGC_SOURCE_ROOT}/stdlib")

add_executable(btgc main.cpp)
target_link_libraries(btgc PRIVATE btgc_driver)
# At <build>/btgc, where scripts and the Makefile look for it.
set_target_properties(btgc PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")

add_executable(btgc_driver_test driver_test.cpp driver_context_test.cpp run_command_test.cpp)
target_link_libraries(btgc_driver_test PRIVATE btgc_driver doctest::doctest)
target_compile_definitions(btgc_driver_test PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
doctest_discover_tests(btgc_driver_test TEST_PREFIX "driver: ")

# btgc ground: the grounding engine, with trials in the simulation (or the symbolic tabletop).
target_sources(btgc_driver PRIVATE ground_command.cpp)
target_link_libraries(btgc_driver PRIVATE btgc_ground btgc_ground_testing btgc_trial)

# btgc plan and btgc export.
target_sources(btgc_driver_test PRIVATE plan_command_test.cpp export_command_test.cpp
                                        ground_command_test.cpp)

# btgc check also loads every scene into the simulator (URDF files, simulable bodies).
target_link_libraries(btgc_driver PRIVATE btgc_sim)

# btgc fmt (the formatter) and btgc lsp (the language server).
target_sources(btgc_driver PRIVATE fmt_command.cpp lsp_command.cpp)
target_link_libraries(btgc_driver PRIVATE btgc_fmt btgc_lsp)
target_sources(btgc_driver_test PRIVATE fmt_command_test.cpp)
