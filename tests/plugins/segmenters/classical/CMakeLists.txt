# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The `classical` segmenter: unit tests of its core (synthetic markings, options, determinism)
# and the accuracy test on simulated frames through the plugin (held-out seeds and layouts).
if(NOT TARGET avm_seg_classical_core)
  return()
endif()
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
avm_add_test(seg_classical_segmenter_test SOURCES classical_segmenter_test.cpp
             LIBS avm_seg_classical_core)
avm_add_test(seg_classical_accuracy_test SOURCES classical_accuracy_test.cpp
             LIBS avm_seg_classical_core avm_eval avm_config avm_rig avm_plugin TIMEOUT 300)
target_compile_definitions(seg_classical_accuracy_test PRIVATE
  AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}")
add_dependencies(seg_classical_accuracy_test classical garage_sim kannala_brandt)
avm_add_test(seg_classical_segmenter_plugin_test SOURCES classical_segmenter_plugin_test.cpp
             LIBS avm_config avm_rig avm_plugin opencv_core opencv_imgproc)
target_compile_definitions(seg_classical_segmenter_plugin_test PRIVATE
  AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}")
add_dependencies(seg_classical_segmenter_plugin_test classical)
