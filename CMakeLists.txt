cmake_minimum_required(VERSION 3.25)
project(weldc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WELDC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WELDC_BENCHMARKS "Build the benchmarks in tests/bench, if Google Benchmark and their anchors (Orocos KDL, Ceres) are found" ON)
option(WELDC_FUZZ "Build the libFuzzer target (clang only) with ASan and UBSan" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(WELDC_FUZZ)
  # Every library is instrumented for coverage, so the fuzzer sees into the checker.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(WELDC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt 9 REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(CLI11 REQUIRED)
# dtl (Debian's libdtl-dev) is header-only and has no CMake package: the unified diffs of
# weldc fmt --diff.
find_path(DTL_INCLUDE_DIR dtl/dtl.hpp REQUIRED DOC "dtl, the diff template library (libdtl-dev)")
# xxHash (Debian's libxxhash-dev) has a pkg-config file and no CMake package: the content
# hashes that tell an incremental build what changed.
find_path(XXHASH_INCLUDE_DIR xxhash.h REQUIRED DOC "xxHash (libxxhash-dev)")
find_library(XXHASH_LIBRARY xxhash REQUIRED DOC "xxHash (libxxhash-dev)")
add_library(weldc_xxhash INTERFACE)
target_include_directories(weldc_xxhash SYSTEM INTERFACE ${XXHASH_INCLUDE_DIR})
target_link_libraries(weldc_xxhash INTERFACE ${XXHASH_LIBRARY})
# tcmalloc (gperftools' minimal one, Debian's libgoogle-perftools-dev; a pkg-config file, no CMake
# package) is the weldc executable's allocator: a compile allocates small objects on every thread
# for every section, and glibc's malloc and free took a tenth of a ship's CPU. Not under the
# sanitizers, which bring allocators of their own.
set(WELDC_TCMALLOC OFF)
if(NOT WELDC_SANITIZE AND NOT WELDC_FUZZ)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(TCMALLOC REQUIRED IMPORTED_TARGET libtcmalloc_minimal)
  set(WELDC_TCMALLOC ON)
endif()
find_package(GTest 1.12 REQUIRED)

enable_testing()
include(GoogleTest)

# One test binary per library, its tests beside the code (foo.cc / foo_test.cc).
# A test's own code is compiled at -O1 (the instrumented build's level), not the release's -O3:
# the time a test runs is mostly in the libraries it calls, which keep their level, while the
# TESTs' expanded macros cost a third of the release build (one heavy file: 22.6 s at -O3, 15.6 s
# at -O1; the tests ran 46.7 s either way). -O0 saved little more and ran the instrumented tests
# 155 s against 112 s. The benchmarks are not built with this function.
# In the instrumented tree, a test's own code has no libFuzzer coverage: only the fuzzer reads it,
# and it calls no test.
function(weldc_test name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE -O1)
  if(WELDC_FUZZ)
    target_compile_options(${name} PRIVATE -fno-sanitize=fuzzer-no-link)
  endif()
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# A test against Orocos KDL through kdl_parser (test-only; scripts/install-deps installs them).
# kdl_parser's CMake package needs ROS 2's build tools: its library and header are found directly.
find_package(orocos_kdl QUIET)
find_library(WELDC_KDL_PARSER kdl_parser)
find_path(WELDC_KDL_PARSER_INCLUDE kdl_parser/kdl_parser.hpp)
function(weldc_kdl_test name)
  if(orocos_kdl_FOUND AND WELDC_KDL_PARSER AND WELDC_KDL_PARSER_INCLUDE)
    weldc_test(${name} ${ARGN})
    target_include_directories(${name} SYSTEM PRIVATE ${WELDC_KDL_PARSER_INCLUDE} ${orocos_kdl_INCLUDE_DIRS})
    target_link_libraries(${name} PRIVATE weldc_driver ${WELDC_KDL_PARSER} ${orocos_kdl_LIBRARIES})
    target_compile_definitions(${name} PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  else()
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "no Orocos KDL or kdl_parser: run scripts/install-deps")
    set_tests_properties(${name} PROPERTIES WILL_FAIL TRUE)
  endif()
endfunction()

add_subdirectory(runtime)
add_subdirectory(grammar)
add_subdirectory(compiler)
add_subdirectory(tests)
if(WELDC_BENCHMARKS)
  find_package(benchmark QUIET)
  find_package(orocos_kdl QUIET)
  find_package(Ceres QUIET)
  if(benchmark_FOUND AND orocos_kdl_FOUND AND Ceres_FOUND)
    add_subdirectory(tests/bench)
  else()
    message(STATUS "weldc: benchmarks not built: Google Benchmark, Orocos KDL or Ceres not found")
  endif()
endif()
if(WELDC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
