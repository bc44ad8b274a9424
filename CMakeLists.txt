cmake_minimum_required(VERSION 3.25)
project(allmin VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ALLMIN_WERROR "Treat compiler warnings as errors" OFF)
option(ALLMIN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ALLMIN_PYTHON "Build the Python module (for /usr/bin/python3)" ON)
option(ALLMIN_TESTS "Build the tests" ON)
option(ALLMIN_BENCH "Build the benchmarks" ON)
# libFuzzer targets (fuzz/): clang only, in a build of their own (scripts/fuzz, build-fuzz/).
option(ALLMIN_FUZZ "Build the libFuzzer targets of fuzz/ with ASan and UBSan (clang)" OFF)
# Compile for x86-64-v3 (AVX2 + FMA, CPUs since 2013) when the building machine has it: about
# 20 % faster dynamics. The binaries then need such a CPU; packagers for older ones turn this
# off. -march=native is avoided so that one build runs on any x86-64-v3 machine.
option(ALLMIN_X86_64_V3 "Compile with -march=x86-64-v3 if this machine supports it" OFF)

# Warnings apply to our own targets only (not to third-party headers, which are SYSTEM).
add_library(allmin_warnings INTERFACE)
target_compile_options(allmin_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                 -Wno-sign-conversion -Wnon-virtual-dtor)
if(ALLMIN_WERROR)
  target_compile_options(allmin_warnings INTERFACE -Werror)
endif()
if(ALLMIN_X86_64_V3)
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS -march=x86-64-v3)
  check_cxx_source_runs("int main() { __builtin_cpu_init();
    return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
    ALLMIN_HAVE_X86_64_V3)
  unset(CMAKE_REQUIRED_FLAGS)
  if(ALLMIN_HAVE_X86_64_V3)
    add_compile_options(-march=x86-64-v3)
    # GCC 12 reports a false -Warray-bounds inside Eigen's AVX packet loads of 3-vectors
    # (the flagged load is behind Eigen's size dispatch and never executes); the portable
    # build keeps the warning, so real out-of-bounds accesses are still caught there
    # and by the ASan/UBSan build of scripts/test.
    target_compile_options(allmin_warnings INTERFACE -Wno-array-bounds)
  endif()
endif()
if(ALLMIN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # GCC's flow-based -Wmaybe-uninitialized misfires on the sanitizers' instrumentation (seen in
  # libstdc++'s <regex> at -O1); the Release build keeps the warning for our code.
  target_compile_options(allmin_warnings INTERFACE -Wno-maybe-uninitialized)
endif()
if(ALLMIN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ALLMIN_FUZZ needs clang (libFuzzer): scripts/fuzz configures build-fuzz/ so")
  endif()
  # Every library gets libFuzzer's coverage counters; only fuzz/'s programs link its main().
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(SUNDIALS 6 REQUIRED CONFIG)  # CVODE, ARKODE (Debian libsundials-dev 6.4)
find_package(Boost 1.74 REQUIRED)  # header-only Boost.Math root finders (TOMS 748)

# Where the bundled model files live: the source tree for builds, share/allmin when installed.
set(ALLMIN_SOURCE_MODEL_DIR "${CMAKE_CURRENT_SOURCE_DIR}/models")
include(GNUInstallDirs)
set(ALLMIN_INSTALL_MODEL_DIR "${CMAKE_INSTALL_FULL_DATADIR}/allmin/models")

# The HTML viewer's script: three.js and viewer/src bundled by esbuild into one file, which
# `allmin view` inlines into each page (viewer/CMakeLists.txt).
set(ALLMIN_VIEWER_BUILD_DIR "${CMAKE_CURRENT_BINARY_DIR}/viewer")
add_subdirectory(viewer)

add_subdirectory(src)

if(ALLMIN_PYTHON)
  add_subdirectory(python)
endif()

if(ALLMIN_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The fuzz targets (ALLMIN_FUZZ), or their replays on the regression files in CTest.
if(ALLMIN_FUZZ OR ALLMIN_TESTS)
  add_subdirectory(fuzz)
endif()

if(ALLMIN_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt")
    add_subdirectory(bench)
  endif()
endif()

install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/allmin/models)
