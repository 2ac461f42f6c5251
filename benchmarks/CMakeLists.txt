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

# --- H2: the `specular` flare remover (flare_benchmark.cpp's header gives the command). ---
if(TARGET specular AND TARGET garage_sim)
  find_package(OpenCV 4 REQUIRED COMPONENTS core)
  add_executable(avm_flare_benchmark flare_benchmark.cpp)
  avm_set_warnings(avm_flare_benchmark)
  target_include_directories(avm_flare_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(avm_flare_benchmark PRIVATE avm_config avm_rig avm_plugin opencv_core
                        benchmark::benchmark)
  target_compile_definitions(avm_flare_benchmark PRIVATE
    AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}" AVM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(avm_flare_benchmark specular garage_sim kannala_brandt)
  set_target_properties(avm_flare_benchmark PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)
endif()

# --- H1: the `lut_stitcher` stitcher (stitcher_benchmark.cpp's header gives the command). ---
if(TARGET avm_lut_stitcher_core AND TARGET kannala_brandt)
  add_executable(avm_stitcher_benchmark stitcher_benchmark.cpp)
  avm_set_warnings(avm_stitcher_benchmark)
  target_include_directories(avm_stitcher_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(avm_stitcher_benchmark PRIVATE avm_lut_stitcher_core avm_config avm_rig
                        avm_plugin opencv_core opencv_imgproc benchmark::benchmark)
  target_compile_definitions(avm_stitcher_benchmark PRIVATE
    AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}" AVM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(avm_stitcher_benchmark kannala_brandt)
  set_target_properties(avm_stitcher_benchmark PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)
endif()

# --- H3: the `classical` segmenter (segmenter_benchmark.cpp's header gives the command). ---
if(TARGET avm_seg_classical_core AND TARGET garage_sim)
  add_executable(avm_segmenter_benchmark segmenter_benchmark.cpp)
  avm_set_warnings(avm_segmenter_benchmark)
  target_include_directories(avm_segmenter_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(avm_segmenter_benchmark PRIVATE avm_seg_classical_core avm_config
                        avm_rig avm_plugin benchmark::benchmark)
  target_compile_definitions(avm_segmenter_benchmark PRIVATE
    AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}" AVM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(avm_segmenter_benchmark garage_sim kannala_brandt)
  set_target_properties(avm_segmenter_benchmark PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)
endif()

# The kernel's semantic extraction (extraction_benchmark.cpp's header gives the command).
if(TARGET garage_sim AND TARGET kannala_brandt)
  add_executable(avm_extraction_benchmark extraction_benchmark.cpp)
  avm_set_warnings(avm_extraction_benchmark)
  target_include_directories(avm_extraction_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(avm_extraction_benchmark PRIVATE avm_frontend avm_config avm_rig avm_plugin
                        benchmark::benchmark)
  find_package(OpenCV 4 REQUIRED COMPONENTS core)
  target_link_libraries(avm_extraction_benchmark PRIVATE opencv_core)
  target_compile_definitions(avm_extraction_benchmark PRIVATE
    AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}" AVM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(avm_extraction_benchmark garage_sim kannala_brandt)
  set_target_properties(avm_extraction_benchmark PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)
endif()

# The semantic ICP matchers, icp_point and icp_line (matcher_benchmark.cpp's header gives the
# command).
if(TARGET avm_matcher_core)
  add_executable(avm_matcher_benchmark matcher_benchmark.cpp)
  avm_set_warnings(avm_matcher_benchmark)
  target_include_directories(avm_matcher_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(avm_matcher_benchmark PRIVATE avm_matcher_core benchmark::benchmark)
  set_target_properties(avm_matcher_benchmark PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)
endif()

# The fusion modes (fusion_benchmark.cpp's header gives the command).
if(TARGET avm_fusion_core AND TARGET avm_garage_sim_core)
  add_executable(avm_fusion_benchmark fusion_benchmark.cpp)
  avm_set_warnings(avm_fusion_benchmark)
  target_include_directories(avm_fusion_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(avm_fusion_benchmark PRIVATE avm_fusion_core avm_garage_sim_core
                        benchmark::benchmark)
  set_target_properties(avm_fusion_benchmark PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)
endif()

# The loop detectors, ordinary and spq (loop_benchmark.cpp's header gives the command). The
# matcher they compose is the build tree's icp_line library.
if(TARGET avm_loops_core)
  add_executable(avm_loop_benchmark loop_benchmark.cpp)
  avm_set_warnings(avm_loop_benchmark)
  target_include_directories(avm_loop_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(avm_loop_benchmark PRIVATE avm_loops_core avm_plugin benchmark::benchmark)
  target_compile_definitions(avm_loop_benchmark PRIVATE
    AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}")
  add_dependencies(avm_loop_benchmark icp_line)
  set_target_properties(avm_loop_benchmark PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)
endif()

# Pose latency across two processes over DDS, beside ddsperf ping/pong (its header gives the
# command; docs/dds.md the figures).
add_executable(avm_dds_latency_benchmark dds_latency_benchmark.cpp)
avm_set_warnings(avm_dds_latency_benchmark)
target_link_libraries(avm_dds_latency_benchmark PRIVATE avm_dds)
set_target_properties(avm_dds_latency_benchmark PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)
