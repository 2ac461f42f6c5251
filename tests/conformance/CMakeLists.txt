# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The plugin conformance suite: every discovered plugin of a family through the same checks.
# By default it covers the build's plugins and the good test plugins; AVM_CONFORMANCE_DIRS
# (colon-separated) replaces that list, e.g. for a third party's out-of-tree plugins:
#   AVM_CONFORMANCE_DIRS=/path/to/plugins build/tests/avm_conformance_test
avm_add_test(avm_conformance_test SOURCES conformance_test.cpp family_exercise.cpp
             LIBS avm_plugin avm_rig avm_config)
target_compile_definitions(avm_conformance_test PRIVATE
  AVM_CONFORMANCE_DEFAULT_DIRS="${AVM_PLUGIN_OUTPUT_DIR}:${AVM_TEST_PLUGIN_DIR}/good:${AVM_TEST_PLUGIN_DIR}/runtime"
  AVM_CONFORMANCE_RIG="${PROJECT_SOURCE_DIR}/tests/data/sim/sim_garage_small_rig.yaml")
add_dependencies(avm_conformance_test avm_test_plugins)
