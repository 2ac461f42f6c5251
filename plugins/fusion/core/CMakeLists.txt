# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# avm_fusion_core: the fusion modes' algorithms (planar kinematics, wheel odometry with
# quantization states, gyro pre-integration, the imu_wheel EKF, standstill detection, the replay
# log), position-independent so that the three plugins (wheel, imu, imu_wheel) link it and the
# tests call it directly. Sees only sdk/ and Eigen.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(avm_fusion_core STATIC
  fusion_estimator.cpp gyro_preintegration.cpp imu_mode.cpp imu_wheel_ekf.cpp
  imu_wheel_mode.cpp planar_pose.cpp standstill.cpp wheel_mode.cpp wheel_odometry.cpp)
set_target_properties(avm_fusion_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(avm_fusion_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(avm_fusion_core PUBLIC avm_sdk Eigen3::Eigen)
avm_set_warnings(avm_fusion_core)
