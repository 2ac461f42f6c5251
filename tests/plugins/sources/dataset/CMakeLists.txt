# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The `dataset` source plugin, through the plugin boundary as the kernel loads it: datasets
# written by avm_dataset's DatasetWriter from test_sensor_source, read back and damaged.
find_package(spdlog REQUIRED)
avm_add_test(dataset_reader_test SOURCES dataset_reader_test.cpp
             LIBS avm_dataset avm_runtime avm_plugin spdlog::spdlog LABELS plugins)
target_compile_definitions(dataset_reader_test PRIVATE
  AVM_TEST_PLUGIN_DIR="${AVM_TEST_PLUGIN_DIR}"
  AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}")
add_dependencies(dataset_reader_test dataset test_sensor_source)
