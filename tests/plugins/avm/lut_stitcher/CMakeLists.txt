# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The lut_stitcher: its core (avm_lut_stitcher_core) and the plugin, on the garage simulator's
# frames (tests/support/sim_frames.h).
if(NOT TARGET avm_lut_stitcher_core)
  return()
endif()
foreach(_name lut_stitcher_test homography_file_test lut_stitcher_plugin_test
              region_assignment_test span_sampler_test)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_name}.cpp)
    continue()
  endif()
  avm_add_test(avm_${_name} SOURCES ${_name}.cpp
               LIBS avm_lut_stitcher_core avm_config avm_rig avm_plugin avm_eval ${OpenCV_LIBS}
               TIMEOUT 300)
  target_compile_definitions(avm_${_name} PRIVATE AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}")
  add_dependencies(avm_${_name} garage_sim kannala_brandt lut_stitcher)
endforeach()
