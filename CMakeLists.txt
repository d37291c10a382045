cmake_minimum_required(VERSION 3.22)
project(linsd VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Real-time lidar-inertial pose daemon (LINS, robocentric iterated ESKF)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(LINS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LINS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(LINS_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(LINS_WERROR "Treat warnings as errors on project code" ON)
set(LINS_SANITIZE "" CACHE STRING "Sanitizers: '', 'address' (ASan+UBSan) or 'thread' (TSan)")
set(LINS_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder (real captures)")

include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PCAP REQUIRED IMPORTED_TARGET libpcap)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

# Sanitizers apply to everything built (project code, tests, tools).
if(LINS_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(LINS_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer
                      $<$<CXX_COMPILER_ID:GNU>:-Wno-tsan>)  # Boost.Asio's fences: a GCC note, not a race
  add_link_options(-fsanitize=thread)
elseif(NOT LINS_SANITIZE STREQUAL "")
  message(FATAL_ERROR "LINS_SANITIZE must be '', 'address' or 'thread'")
endif()
if(LINS_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LINS_BUILD_FUZZERS needs clang (CC=clang CXX=clang++)")
  endif()
  # Instrument every library for coverage so libFuzzer sees the decoders' branches.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Project-code defaults: C++20, warnings (as errors), include roots.
add_library(lins_options INTERFACE)
target_compile_features(lins_options INTERFACE cxx_std_20)
target_compile_options(lins_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual
  -Wdouble-promotion -Wimplicit-fallthrough
  $<$<BOOL:${LINS_WERROR}>:-Werror>)
# Release (-O3; the packages, tools/build-deb.sh) with GCC 12: -O3's inlining surfaces the same
# -Warray-bounds/-Wstringop-overflow/-Wrestrict false positives inside libstdc++'s std::string
# that the PCH section below hides (GCC PRs 105329, 105651; fixed in 13). The -O2 builds keep them.
target_compile_options(lins_options INTERFACE
  $<$<AND:$<CONFIG:Release>,$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-array-bounds;-Wno-stringop-overflow;-Wno-restrict>)
target_include_directories(lins_options INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)

# Header-only shared types (include/lins/common).
add_library(lins_common INTERFACE)
target_link_libraries(lins_common INTERFACE lins_options)

# The navigation kernel (include/lins/nav): SO(3), the midpoint strapdown step and the IMU ring,
# header-only, below the estimator, mapping and fusion layers that all use it.
add_library(lins_nav INTERFACE)
target_link_libraries(lins_nav INTERFACE lins_common Eigen3::Eigen)

# Layers, in dependency order. Each subdirectory defines its own library target.
foreach(dir drivers src/core src/trajectory src/io src/frontend src/estimator src/mapping src/fusion src/pipeline src/app tools)
  add_subdirectory(${dir})
endforeach()

if(LINS_BUILD_TESTS OR LINS_BUILD_BENCHMARKS OR LINS_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests)
endif()

add_subdirectory(systemd)

# Precompiled headers (GCC only): the standard-library, Eigen and gtest headers that almost every
# file includes are parsed once per build instead of once per file (src/precompiled/). Every
# target reuses one of two PCHs, so they must share its language flags; where GCC finds a PCH
# unusable for a file (other code-generation options) it silently parses the headers instead.
option(LINS_PCH "Precompiled standard-library/Eigen/gtest headers (GCC builds)" ON)
if(LINS_PCH AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  function(lins_collect_targets dir out)
    get_property(found DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
    get_property(subdirs DIRECTORY "${dir}" PROPERTY SUBDIRECTORIES)
    foreach(sub ${subdirs})
      lins_collect_targets("${sub}" sub_found)
      list(APPEND found ${sub_found})
    endforeach()
    set(${out} ${found} PARENT_SCOPE)
  endfunction()
  lins_collect_targets("${PROJECT_SOURCE_DIR}" lins_all_targets)

  add_library(lins_pch STATIC EXCLUDE_FROM_ALL src/precompiled/precompiled_anchor.cpp)
  target_link_libraries(lins_pch PRIVATE lins_options Eigen3::Eigen)
  target_precompile_headers(lins_pch PRIVATE src/precompiled/precompiled.hpp)
  if(LINS_BUILD_TESTS)
    find_package(GTest REQUIRED)  # its imported targets are local to tests/; import them here too
    add_library(lins_pch_tests STATIC EXCLUDE_FROM_ALL src/precompiled/precompiled_tests_anchor.cpp)
    target_link_libraries(lins_pch_tests PRIVATE lins_options Eigen3::Eigen GTest::gtest)
    target_precompile_headers(lins_pch_tests PRIVATE src/precompiled/precompiled_tests.hpp)
  endif()

  # GCC 12's -Warray-bounds, -Wstringop-overflow and -Wrestrict false positives in std::string
  # concatenation (GCC PRs 105329, 105651; fixed in 13) are normally hidden because they point
  # into libstdc++; through a PCH they are not. Builds without the PCH keep those warnings.
  if(CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    set(lins_pch_flags -Wno-array-bounds -Wno-stringop-overflow -Wno-restrict)
  endif()
  foreach(t ${lins_all_targets})
    get_target_property(type ${t} TYPE)
    if(NOT type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|OBJECT_LIBRARY|SHARED_LIBRARY)$")
      continue()
    endif()
    get_target_property(sources ${t} SOURCES)
    list(FILTER sources INCLUDE REGEX "\\.cpp$")
    if(NOT sources)
      continue()
    endif()
    get_target_property(libs ${t} LINK_LIBRARIES)
    if(LINS_BUILD_TESTS AND "GTest::gtest" IN_LIST libs)
      target_precompile_headers(${t} REUSE_FROM lins_pch_tests)
    else()
      target_precompile_headers(${t} REUSE_FROM lins_pch)
    endif()
    target_compile_options(${t} PRIVATE ${lins_pch_flags})
  endforeach()
endif()
