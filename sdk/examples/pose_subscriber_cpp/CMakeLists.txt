# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# A minimal subscriber to avm-slam's poses and status, in C++ over Cyclone DDS's C API
# (docs/dds.md). Build it against an installed avm-slam:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<avm-slam install prefix> && cmake --build build
#   build/pose_subscriber_cpp 0 100     # domain 0, stop after 100 poses
cmake_minimum_required(VERSION 3.22)
project(avm_example_pose_subscriber_cpp LANGUAGES C CXX)
find_package(CycloneDDS REQUIRED)
find_package(AvmSlamSdk 0.1 REQUIRED)  # AvmSlamSdk_IDL_DIR: the message types

idlc_generate(TARGET subscriber_types DEFAULT_EXTENSIBILITY final INCLUDES ${AvmSlamSdk_IDL_DIR}
              FILES ${AvmSlamSdk_IDL_DIR}/builtin_interfaces.idl ${AvmSlamSdk_IDL_DIR}/std_msgs.idl
                    ${AvmSlamSdk_IDL_DIR}/geometry_msgs.idl ${AvmSlamSdk_IDL_DIR}/avm_slam_msgs.idl)
add_executable(pose_subscriber_cpp pose_subscriber.cpp)
set_target_properties(pose_subscriber_cpp PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_link_libraries(pose_subscriber_cpp PRIVATE subscriber_types CycloneDDS::ddsc)
