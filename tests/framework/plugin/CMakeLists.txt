# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
avm_add_test(avm_plugin_test
  SOURCES elf_check_test.cpp plugin_library_test.cpp plugin_registry_test.cpp
          load_probe_test.cpp instance_host_test.cpp
  LIBS avm_plugin)
target_compile_definitions(avm_plugin_test PRIVATE AVM_TEST_PLUGIN_DIR="${AVM_TEST_PLUGIN_DIR}")
add_dependencies(avm_plugin_test avm_test_plugins)
