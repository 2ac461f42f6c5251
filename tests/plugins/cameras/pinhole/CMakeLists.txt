# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The `pinhole` camera-model plugin, loaded through the registry and checked against OpenCV.
find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d)
avm_add_test(pinhole_camera_test SOURCES pinhole_camera_test.cpp LIBS avm_plugin ${OpenCV_LIBS})
target_compile_definitions(pinhole_camera_test PRIVATE
  AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}")
add_dependencies(pinhole_camera_test pinhole)
