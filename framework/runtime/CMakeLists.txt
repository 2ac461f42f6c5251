# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# avm_runtime: owned sensor events, per-sensor queues, the reorder buffer, the offline and
# real-time executors, the data clock and the initialization gate.
find_package(spdlog REQUIRED)
add_library(avm_runtime STATIC
  event_source.cpp
  initialization_gate.cpp
  offline_executor.cpp
  real_time_executor.cpp
  reorder_buffer.cpp
  run_counts.cpp
  sensor_event.cpp
  sensor_queue.cpp)
avm_set_warnings(avm_runtime)
target_include_directories(avm_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(avm_runtime PUBLIC avm_sdk PRIVATE avm_io spdlog::spdlog)
