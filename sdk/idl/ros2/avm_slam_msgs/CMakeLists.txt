# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
#
# ROS 2 package of avm-slam's status message: copy this folder into a colcon workspace's src/
# and `colcon build --packages-select avm_slam_msgs` (docs/dds.md). Not part of avm-slam's own
# build, which compiles sdk/idl/ with idlc instead.
cmake_minimum_required(VERSION 3.8)
project(avm_slam_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Status.msg"
  DEPENDENCIES builtin_interfaces std_msgs)

ament_package()
