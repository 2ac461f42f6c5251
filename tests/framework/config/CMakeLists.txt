# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
avm_add_test(avm_config_test
  SOURCES config_loader_test.cpp config_schema_test.cpp config_test.cpp document_test.cpp
          document_emitter_test.cpp effective_access_test.cpp nearest_name_test.cpp
          override_test.cpp param_conversion_test.cpp problem_test.cpp
          registry_plugin_schemas_test.cpp scalar_syntax_test.cpp schema_test.cpp
          source_file_test.cpp validator_test.cpp
  LIBS avm_config)
target_compile_definitions(avm_config_test PRIVATE AVM_TEST_PLUGIN_DIR="${AVM_TEST_PLUGIN_DIR}")
add_dependencies(avm_config_test avm_test_plugins)
