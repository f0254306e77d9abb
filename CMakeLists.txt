cmake_minimum_required(VERSION 3.25)
project(btgc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)            # Simbody 3.7 and ANTLR 4.7.2 output do not build as C++20
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Debian's libsimbody is built without NDEBUG; compiling against it with -DNDEBUG changes class
# layouts and crashes in realizeTopology(). So Release is -O2 without NDEBUG (see docs/decisions).
set(CMAKE_CXX_FLAGS_RELEASE "-O2" CACHE STRING "" FORCE)
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g" CACHE STRING "" FORCE)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(BTGC_WERROR "Treat compiler warnings as errors" OFF)
option(BTGC_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(BTGC_WERROR)
  add_compile_options(-Werror)
endif()

find_package(Threads REQUIRED)
find_package(doctest REQUIRED CONFIG)
include(doctest)
enable_testing()

# Where the stdlib and examples live, so tests and the binary can find them without installing.
set(BTGC_SOURCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}")

# Every folder that exists joins the build; folders are added in dependency order.
foreach(dir
    compiler/base compiler/diagnostics compiler/ast compiler/parse compiler/model compiler/check
    compiler/plan compiler/emit runtime/bt runtime/sim runtime/arm runtime/sense
    compiler/ground runtime/trial compiler/fmt compiler/lsp compiler/driver tests bench fuzz)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
