# rainslide: a particle model of rain-induced shallow landslides, for the classroom.
cmake_minimum_required(VERSION 3.25)
project(rainslide VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RAINSLIDE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RAINSLIDE_BUILD_TESTS "Build the Catch2 test suite" ON)
# Off: the engine's 2-lane SIMD code only (SSE2, what a CPU without AVX2 runs), for CI.
# libFuzzer targets (fuzz/, preset "fuzz", tools/fuzz.sh); needs clang.
option(RAINSLIDE_FUZZ "Build the libFuzzer targets of fuzz/ (clang)" OFF)
option(RAINSLIDE_AVX2 "Let the engine use AVX2 where the CPU has it (x86-64)" ON)
# Eigen (and Catch2 in the tests) parsed once per target, not once per file: about a third of
# a build's time. Off for the compile database clang-tidy reads (tools/lint.sh), which cannot
# load GCC's precompiled headers.
option(RAINSLIDE_PCH "Precompile the third-party headers every file includes" ON)
function(rainslide_precompile target)
  if(RAINSLIDE_PCH)
    target_precompile_headers(${target} PRIVATE <Eigen/Core> ${ARGN})
  endif()
endfunction()

# One warning set and one floating-point contract for every target: -ffp-contract=off keeps
# results bit-identical between the Release, Debug and sanitizer builds (no fused multiply-add).
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(NOT RAINSLIDE_AVX2)
  add_compile_definitions(RAINSLIDE_NO_AVX2)
endif()
if(RAINSLIDE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
set(CURSES_NEED_NCURSES TRUE)
set(CURSES_NEED_WIDE TRUE)
find_package(Curses REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS iostreams filesystem)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Paths the app needs at run time: its own Lua library and the shipped scenarios. The build tree
# is used when running from it; the install tree otherwise.
set(RAINSLIDE_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(src/engine)
add_subdirectory(src/stats)
add_subdirectory(src/script)
add_subdirectory(src/export)
add_subdirectory(src/tui)
add_subdirectory(src/app)
add_subdirectory(bench)

if(RAINSLIDE_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
  add_subdirectory(tests)
endif()
if(RAINSLIDE_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "RAINSLIDE_FUZZ needs clang (libFuzzer): use the preset \"fuzz\"")
endif()
if(RAINSLIDE_BUILD_TESTS OR RAINSLIDE_FUZZ)
  add_subdirectory(fuzz)
endif()
