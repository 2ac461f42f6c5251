# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
find_package(spdlog REQUIRED)
avm_add_test(avm_runtime_test
  SOURCES data_clock_test.cpp event_source_test.cpp initialization_gate_test.cpp
          offline_executor_test.cpp real_time_executor_test.cpp reorder_buffer_test.cpp
          run_counts_test.cpp sensor_event_test.cpp sensor_queue_test.cpp
  LIBS avm_runtime avm_plugin spdlog::spdlog)
target_compile_definitions(avm_runtime_test PRIVATE AVM_TEST_PLUGIN_DIR="${AVM_TEST_PLUGIN_DIR}")
add_dependencies(avm_runtime_test avm_test_plugins)
