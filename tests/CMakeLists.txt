# Tests (GoogleTest via ctest), benchmarks (Google Benchmark) and fuzzers (libFuzzer).
include(GoogleTest)

# Test support: shared-data lookup and a global allocation counter.
add_library(lins_test_support STATIC EXCLUDE_FROM_ALL support/shared_data.cpp support/child_process.cpp)
target_link_libraries(lins_test_support PUBLIC lins_options)
target_compile_definitions(lins_test_support PUBLIC LINS_SHARED_DIR="${LINS_SHARED_DIR}")
# Replaces global operator new/delete; link it only into programs that count allocations.
add_library(lins_alloc_counter OBJECT EXCLUDE_FROM_ALL support/alloc_counter.cpp)
target_link_libraries(lins_alloc_counter PUBLIC lins_options)

# lins_add_gtest(NAME SOURCES... LIBS ...): one test binary, each TEST registered with ctest.
function(lins_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(NOT LINS_BUILD_TESTS)
    # Keep the target defined (so module CMakeLists can configure it) but never build or run it.
    add_executable(${name} EXCLUDE_FROM_ALL ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} lins_test_support GTest::gtest GTest::gtest_main)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} lins_test_support GTest::gtest GTest::gtest_main)
  # ctest names are "<binary>.<Suite>.<Test>", so `ctest -R velodyne` selects a module.
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 TEST_PREFIX "${name}."
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

# lins_add_benchmark(NAME SOURCES... LIBS ...)
function(lins_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(LINS_BUILD_BENCHMARKS)
    add_executable(${name} ${ARG_SOURCES})
  else()
    add_executable(${name} EXCLUDE_FROM_ALL ${ARG_SOURCES})
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} lins_test_support benchmark::benchmark)
endfunction()

# lins_add_fuzzer(NAME SOURCE LIBS ...): a libFuzzer target (clang only).
function(lins_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(LINS_BUILD_FUZZERS)
    add_executable(${name} ${ARG_SOURCES})
    # All project code is already compiled with -fsanitize=fuzzer-no-link (root CMakeLists).
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE ${ARG_LIBS})
    set_property(GLOBAL APPEND PROPERTY LINS_FUZZERS ${name})
  endif()
endfunction()

find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# LINS_TEST_MODULES (optional, ;-list of tests/ subfolders) restricts which suites are configured.
set(LINS_TEST_MODULES "" CACHE STRING "Only these tests/ subfolders (empty = all)")
foreach(module core velodyne robosense xsens io trajectory estimator mapping fusion pipeline eval
               sim e2e reliability accuracy)
  if(LINS_TEST_MODULES AND NOT module IN_LIST LINS_TEST_MODULES)
    continue()
  endif()
  add_subdirectory(${module})
endforeach()
