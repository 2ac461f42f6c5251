# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The semantic ICP matchers (plugins/matchers/): one executable for both variants, testing the
# core (avm_matcher_core) on synthetic semantic scenes (semantic_scene.h) and the `icp_point` /
# `icp_line` libraries through the build tree's registry.
if(NOT TARGET avm_matcher_core)
  return()
endif()
avm_add_test(matcher_test
             SOURCES semantic_icp_test.cpp match_score_test.cpp icp_matcher_plugin_test.cpp
             LIBS avm_matcher_core avm_plugin TIMEOUT 300)
target_compile_definitions(matcher_test PRIVATE AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}")
add_dependencies(matcher_test icp_point icp_line)
