cmake_minimum_required(VERSION 3.25)
project(jamdem VERSION 0.1.0 LANGUAGES CXX)

option(JAMDEM_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(JAMDEM_BUILD_BENCH "Build the Google Benchmark executable" ${PROJECT_IS_TOP_LEVEL})
option(JAMDEM_NATIVE "Optimise for the build machine (-march=native)" OFF)
option(JAMDEM_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(JAMDEM_SANITIZE_THREAD "Build with the thread sanitizer (data races between threads)" OFF)
option(JAMDEM_BUILD_PYTHON "Build the Python module (needs pybind11 and Python's headers)" ON)
option(JAMDEM_FUZZ "Build the libFuzzer targets (clang; tests/fuzz, ctest -L fuzz)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(fmt CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(Threads REQUIRED)
# MPI is optional: with it, `mpirun -np K jamdem sweep ...` spreads the points over ranks.
find_package(MPI COMPONENTS CXX)

# Warnings and reproducibility flags for every jamdem target, each of which links it PRIVATE (a
# consumer of the installed library gets none of them). -ffp-contract=off keeps results
# bit-identical whether or not the compiler would fuse multiply-adds (the library also passes
# it on to consumers: src/CMakeLists.txt); -fno-math-errno lets sqrt inline (jamdem never reads
# errno), with identical results.
add_library(jamdem_flags INTERFACE)
target_compile_options(jamdem_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -ffp-contract=off -fno-math-errno)
if(JAMDEM_NATIVE)
  target_compile_options(jamdem_flags INTERFACE -march=native)
endif()
# A UBSan report aborts (-fno-sanitize-recover=all), so that it fails the test that shows it.
if(JAMDEM_SANITIZE OR JAMDEM_FUZZ)
  target_compile_options(jamdem_flags INTERFACE -fsanitize=address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(jamdem_flags INTERFACE -fsanitize=address,undefined)
endif()
if(JAMDEM_FUZZ)
  target_compile_options(jamdem_flags INTERFACE -fsanitize=fuzzer-no-link)
endif()
if(JAMDEM_SANITIZE_THREAD)
  target_compile_options(jamdem_flags INTERFACE -fsanitize=thread)
  target_link_options(jamdem_flags INTERFACE -fsanitize=thread)
endif()

include(GNUInstallDirs)
add_subdirectory(src)
add_subdirectory(apps/jamdem)
# A sanitized extension module cannot be loaded by a plain interpreter.
if(JAMDEM_BUILD_PYTHON AND NOT (JAMDEM_SANITIZE OR JAMDEM_SANITIZE_THREAD))
  add_subdirectory(python)
endif()
include(cmake/package.cmake)

if(JAMDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(JAMDEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(JAMDEM_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
