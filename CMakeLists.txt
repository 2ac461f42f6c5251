# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
cmake_minimum_required(VERSION 3.22)
project(avm-slam VERSION 0.1.0 LANGUAGES C CXX)

option(AVM_BUILD_TESTS "Build the GoogleTest suites and register them with CTest" ON)
option(AVM_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(AvmWarnings)

# Build-tree layout mirrors the install layout (bin/, lib/, lib/avm-slam/plugins/), so the
# build-tree avm-slam finds the build-tree plugins relative to itself without installing.
set(AVM_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/avm-slam/plugins)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(AVM_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/${AVM_PLUGIN_INSTALL_DIR})

find_package(Git QUIET)
set(AVM_GIT_SHA "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                  OUTPUT_VARIABLE _sha OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                  RESULT_VARIABLE _sha_rc)
  if(_sha_rc EQUAL 0 AND _sha)
    set(AVM_GIT_SHA ${_sha})
  endif()
endif()

add_subdirectory(sdk)
add_subdirectory(framework)
add_subdirectory(plugins)

if(AVM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AVM_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
