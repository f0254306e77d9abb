# Language-server tests (added from compiler/lsp/CMakeLists.txt):
# - golden sessions: sessions/NAME.session in, sessions/NAME.expected out, one ctest each;
# - the random-edit test: thousands of seeded edits through a Session;
# - the npm tests: a real LSP client (vscode-jsonrpc) driving `btgc lsp`, and the TextMate
#   grammar tokenising sample files (vscode-textmate + vscode-oniguruma).
find_package(nlohmann_json 3 REQUIRED CONFIG)

add_executable(btgc_lsp_session_test session_test.cpp)
target_link_libraries(btgc_lsp_session_test PRIVATE btgc_lsp nlohmann_json::nlohmann_json)
target_compile_definitions(btgc_lsp_session_test PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")

file(GLOB lsp_sessions CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/sessions/*.session")
foreach(session ${lsp_sessions})
  get_filename_component(name "${session}" NAME_WE)
  add_test(NAME "lsp: session ${name}" COMMAND btgc_lsp_session_test "${session}")
  set_tests_properties("lsp: session ${name}" PROPERTIES LABELS lsp TIMEOUT 60)
endforeach()

# Thousands of seeded random edits through a Session (see the file for what is checked).
add_executable(btgc_lsp_edit_fuzz_test edit_fuzz_test.cpp)
target_link_libraries(btgc_lsp_edit_fuzz_test PRIVATE btgc_lsp doctest::doctest nlohmann_json::nlohmann_json)
target_compile_definitions(btgc_lsp_edit_fuzz_test PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
add_test(NAME "lsp: random edits" COMMAND btgc_lsp_edit_fuzz_test)
set_tests_properties("lsp: random edits" PROPERTIES LABELS lsp TIMEOUT 120)

# The npm tests (node from Debian's nodejs; dependencies from tests/lsp/package-lock.json,
# installed once into the build tree). Skipped, with a message, only where node is missing.
set(lsp_node_dir "${CMAKE_CURRENT_BINARY_DIR}/node")
add_test(NAME "lsp: end-to-end with vscode-languageserver-protocol"
         COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run_node_test.sh" "${lsp_node_dir}"
                 "${CMAKE_CURRENT_SOURCE_DIR}/e2e.test.js")
set_tests_properties("lsp: end-to-end with vscode-languageserver-protocol" PROPERTIES
    LABELS lsp TIMEOUT 180 SKIP_RETURN_CODE 77
    ENVIRONMENT "BTGC=$<TARGET_FILE:btgc>;BTGC_SOURCE_ROOT=${BTGC_SOURCE_ROOT}")
add_test(NAME "lsp: TextMate grammar with vscode-textmate"
         COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run_node_test.sh" "${lsp_node_dir}"
                 "${CMAKE_CURRENT_SOURCE_DIR}/textmate.test.js")
set_tests_properties("lsp: TextMate grammar with vscode-textmate" PROPERTIES
    LABELS lsp TIMEOUT 180 SKIP_RETURN_CODE 77
    ENVIRONMENT "BTGC_SOURCE_ROOT=${BTGC_SOURCE_ROOT}")
