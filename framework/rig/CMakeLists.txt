# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# avm_rig: the rig (cameras, BEV geometry, IMU, wheels, time offsets) loaded from rig.yaml with
# the configuration's checking machinery.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core)
add_library(avm_rig STATIC
  bev_geometry.cpp
  bev_homography.cpp
  calibration_import.cpp
  rig.cpp
  rig_loader.cpp
  rig_pose.cpp
  rig_schema.cpp
  sdk_rig.cpp)
avm_set_warnings(avm_rig)
target_include_directories(avm_rig PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(avm_rig PUBLIC avm_config avm_sdk Eigen3::Eigen PRIVATE opencv_core)
