# The parser is generated from grammar/Btg.g4 at build time; the generated C++ stays in the build
# tree. Only the .cpp files of this folder see ANTLR headers.
find_package(antlr4-runtime 4.9 REQUIRED CONFIG)
find_program(ANTLR4_TOOL antlr4 REQUIRED)  # the Debian wrapper (java -jar has no class path)

set(BTG_GRAMMAR "${BTGC_SOURCE_ROOT}/grammar/Btg.g4")
set(BTG_GENERATED_DIR "${CMAKE_CURRENT_BINARY_DIR}/generated")
set(BTG_GENERATED_SOURCES
    "${BTG_GENERATED_DIR}/BtgLexer.cpp" "${BTG_GENERATED_DIR}/BtgParser.cpp"
    "${BTG_GENERATED_DIR}/BtgVisitor.cpp" "${BTG_GENERATED_DIR}/BtgBaseVisitor.cpp")
set(BTG_GENERATED_HEADERS
    "${BTG_GENERATED_DIR}/BtgLexer.h" "${BTG_GENERATED_DIR}/BtgParser.h"
    "${BTG_GENERATED_DIR}/BtgVisitor.h" "${BTG_GENERATED_DIR}/BtgBaseVisitor.h")
add_custom_command(
  OUTPUT ${BTG_GENERATED_SOURCES} ${BTG_GENERATED_HEADERS}
  COMMAND "${ANTLR4_TOOL}" -Dlanguage=Cpp -visitor -no-listener -Werror -Xexact-output-dir
          -package btgc::grammar -o "${BTG_GENERATED_DIR}" "${BTG_GRAMMAR}"
  DEPENDS "${BTG_GRAMMAR}"
  COMMENT "Generating the .btg lexer and parser from grammar/Btg.g4"
  VERBATIM)

# clang 14 rejects the 4.9 runtime's Vocabulary.h (a const member without initializer makes its
# defaulted constructor deleted there); the fuzz build, which needs clang, uses a patched copy.
set(BTG_ANTLR_INCLUDE_DIR "${ANTLR4_INCLUDE_DIR}")
if(BTGC_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(BTG_ANTLR_INCLUDE_DIR "${CMAKE_CURRENT_BINARY_DIR}/antlr4-runtime-clang")
  file(COPY "${ANTLR4_INCLUDE_DIR}/" DESTINATION "${BTG_ANTLR_INCLUDE_DIR}")
  file(READ "${BTG_ANTLR_INCLUDE_DIR}/Vocabulary.h" vocabulary)
  string(REGEX REPLACE "(const _[a-zA-Z]+Names);" "\\1{};" vocabulary "${vocabulary}")
  file(WRITE "${BTG_ANTLR_INCLUDE_DIR}/Vocabulary.h" "${vocabulary}")
endif()

# Generated code is not ours to fix: compile it with warnings off, in its own library.
add_library(btgc_parse_grammar STATIC ${BTG_GENERATED_SOURCES})
set_source_files_properties(${BTG_GENERATED_SOURCES} PROPERTIES COMPILE_OPTIONS "-w")
target_include_directories(btgc_parse_grammar SYSTEM PUBLIC "${BTG_GENERATED_DIR}" "${BTG_ANTLR_INCLUDE_DIR}")
target_link_libraries(btgc_parse_grammar PUBLIC antlr4_shared)

add_library(btgc_parse STATIC
    parse.cpp lex.cpp build_ast.cpp syntax_error.cpp   # these include ANTLR
    utf8.cpp comments.cpp parse_cache.cpp moved_copy.cpp)
target_link_libraries(btgc_parse
    PUBLIC btgc_ast btgc_diagnostics btgc_base
    PRIVATE btgc_parse_grammar)

add_executable(btgc_parse_test
    parse_test.cpp lex_test.cpp build_ast_test.cpp syntax_error_test.cpp
    utf8_test.cpp comments_test.cpp parse_cache_test.cpp)
target_link_libraries(btgc_parse_test PRIVATE btgc_parse doctest::doctest)
target_compile_definitions(btgc_parse_test PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
doctest_discover_tests(btgc_parse_test)

# Coverage-guided fuzzing of Parse() (clang only): cmake -DCMAKE_CXX_COMPILER=clang++ -DBTGC_FUZZ=ON
if(BTGC_FUZZ)
  set(BTGC_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined)
  target_compile_options(btgc_parse PRIVATE ${BTGC_FUZZ_FLAGS})
  target_compile_options(btgc_parse_grammar PRIVATE ${BTGC_FUZZ_FLAGS})
  add_executable(btgc_parse_fuzz parse_fuzz.cpp)
  target_compile_options(btgc_parse_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(btgc_parse_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(btgc_parse_fuzz PRIVATE btgc_parse)
endif()
