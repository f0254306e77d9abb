# The language server: JSON-RPC over stdio, documents, analyses (check + lint) and the features.
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(Threads REQUIRED)

add_library(btgc_lsp STATIC
    session.cpp server.cpp json_rpc.cpp document.cpp analysis.cpp index.cpp features.cpp
    completion.cpp)
target_link_libraries(btgc_lsp
    PUBLIC btgc_check btgc_diagnostics btgc_base
    PRIVATE btgc_fmt btgc_parse btgc_ast nlohmann_json::nlohmann_json Threads::Threads)

# The tests (golden sessions, the npm end-to-end and TextMate tests, the random-edit test) live
# in tests/lsp, next to their data.
add_subdirectory("${BTGC_SOURCE_ROOT}/tests/lsp" "${CMAKE_BINARY_DIR}/tests/lsp")
