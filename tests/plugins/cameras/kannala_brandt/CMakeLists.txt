# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The `kannala_brandt` camera-model plugin, loaded through the registry and checked against
# cv::fisheye where the two models agree (z > 0).
find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d)
avm_add_test(kannala_brandt_camera_test SOURCES kannala_brandt_camera_test.cpp
             LIBS avm_plugin ${OpenCV_LIBS})
target_compile_definitions(kannala_brandt_camera_test PRIVATE
  AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}")
add_dependencies(kannala_brandt_camera_test kannala_brandt)
