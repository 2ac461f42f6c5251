# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# Google Benchmark programs (docs/pose-graph.md gives the commands and the figures measured).
find_package(benchmark REQUIRED)

add_executable(avm_pose_graph_benchmark pose_graph_benchmark.cpp)
avm_set_warnings(avm_pose_graph_benchmark)
target_link_libraries(avm_pose_graph_benchmark PRIVATE avm_backend benchmark::benchmark)
target_compile_definitions(avm_pose_graph_benchmark PRIVATE
  AVM_POSEGRAPH_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/posegraph")
set_target_properties(avm_pose_graph_benchmark PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)

# The garage simulator: BEV and fisheye frames/s, IMU and wheel samples/s, world and texture
# build (its header gives the command). Camera models come from the build tree's plugins.
if(TARGET avm_garage_sim_core)
  add_executable(avm_garage_sim_benchmark garage_sim_benchmark.cpp)
  avm_set_warnings(avm_garage_sim_benchmark)
  target_link_libraries(avm_garage_sim_benchmark PRIVATE avm_garage_sim_core avm_plugin
                        benchmark::benchmark)
  target_compile_definitions(avm_garage_sim_benchmark PRIVATE
    AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}")
  add_dependencies(avm_garage_sim_benchmark kannala_brandt)
  set_target_properties(avm_garage_sim_benchmark PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)
endif()
