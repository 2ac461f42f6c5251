# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The `mei` camera-model plugin, loaded through the registry and checked against cv::omnidir
# (OpenCV contrib's ccalib module).
find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d ccalib)
avm_add_test(mei_camera_test SOURCES mei_camera_test.cpp LIBS avm_plugin ${OpenCV_LIBS})
target_compile_definitions(mei_camera_test PRIVATE
  AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}")
add_dependencies(mei_camera_test mei)
