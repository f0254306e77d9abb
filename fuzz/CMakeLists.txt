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
