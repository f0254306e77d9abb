# libFuzzer targets. Not part of the normal build or CI: they need clang and a build whose every
# library is instrumented (see fuzz/README.md for the configure line).
if(NOT BTGC_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "BTGC_FUZZ=ON needs clang (libFuzzer); configure with CXX=clang++")
  return()
endif()
if(NOT TARGET btgc_driver)
  message(WARNING "fuzz: btgc_driver is not part of this build; nothing to fuzz")
  return()
endif()

add_executable(btgc_fuzz_check fuzz_check.cpp)
target_link_libraries(btgc_fuzz_check PRIVATE btgc_driver btgc_test_support)
target_compile_definitions(btgc_fuzz_check PRIVATE BTGC_SOURCE_ROOT="${BTGC_SOURCE_ROOT}")
target_compile_options(btgc_fuzz_check PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(btgc_fuzz_check PRIVATE -fsanitize=fuzzer,address,undefined)

# clang rejects a header of Debian's ANTLR 4.9 runtime that g++ accepts (Vocabulary's const
# vector members have no initializer, so InterpreterData cannot be default-constructed). This build
# compiles the parser against a copy of the headers with those members given `{}` initializers,
# which changes nothing in the library's layout. Only BTGC_FUZZ builds are affected.
find_package(antlr4-runtime 4.9 REQUIRED CONFIG)
if(TARGET btgc_parse_grammar)
  set(patched_antlr "${CMAKE_CURRENT_BINARY_DIR}/antlr4-runtime-for-clang")
  file(COPY "${ANTLR4_INCLUDE_DIR}/" DESTINATION "${patched_antlr}")
  file(READ "${patched_antlr}/Vocabulary.h" vocabulary)
  string(REGEX REPLACE "(std::vector<std::string> const _[a-zA-Z]+Names);" "\\1{};" vocabulary
         "${vocabulary}")
  file(WRITE "${patched_antlr}/Vocabulary.h" "${vocabulary}")
  # A plain -I directory is searched before the -isystem one the parse folder adds.
  target_include_directories(btgc_parse_grammar BEFORE PUBLIC "${patched_antlr}")
endif()
