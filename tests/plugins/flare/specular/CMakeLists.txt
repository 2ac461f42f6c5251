# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The `specular` flare remover: its core (avm_flare_specular_core) on synthetic images, and the
# plugin through the registry on the garage simulator's frames against their truth.
if(NOT TARGET avm_flare_specular_core)
  return()
endif()
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
avm_add_test(specular_layer_test SOURCES specular_layer_test.cpp
             LIBS avm_flare_specular_core opencv_core opencv_imgproc)
avm_add_test(specular_plugin_test SOURCES specular_plugin_test.cpp
             LIBS avm_config avm_rig avm_plugin opencv_core opencv_imgproc TIMEOUT 300)
target_compile_definitions(specular_plugin_test PRIVATE
  AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}")
add_dependencies(specular_plugin_test specular garage_sim kannala_brandt)
