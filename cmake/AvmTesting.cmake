# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# avm_add_test(NAME SOURCES a_test.cpp ... [LIBS lib ...] [LABELS l ...] [TIMEOUT s])
# One GoogleTest executable registered with CTest test by test (gtest_discover_tests).
# Tests read fixtures from tests/data through AVM_TEST_DATA_DIR.
#
# Every test executable reuses one precompiled header of GoogleTest, GoogleMock and the standard
# headers the tests use most (avm_test_pch): they would otherwise be parsed once per test
# translation unit, the largest share of a clean build's time. Only headers every test can
# find without extra include paths go into it.
include(GoogleTest)
find_package(GTest REQUIRED)
# An executable, so that it is compiled with the tests' flags (-fPIE): a header precompiled
# with other code-generation flags is refused.
add_executable(avm_test_pch ${CMAKE_CURRENT_LIST_DIR}/avm_test_pch.cpp)
target_link_libraries(avm_test_pch PRIVATE GTest::gmock GTest::gtest)
avm_set_warnings(avm_test_pch)
target_precompile_headers(avm_test_pch PRIVATE
  <gmock/gmock.h> <gtest/gtest.h>
  <algorithm> <cmath> <cstdint> <filesystem> <fstream> <functional> <map> <memory> <optional>
  <sstream> <stdexcept> <string> <vector>)
function(avm_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  avm_set_warnings(${name})
  target_precompile_headers(${name} REUSE_FROM avm_test_pch)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    AVM_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    AVM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}")
endfunction()
