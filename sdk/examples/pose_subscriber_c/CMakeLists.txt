# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# A minimal subscriber to avm-slam's poses, in C with Cyclone DDS (docs/dds.md). Build it
# against an installed avm-slam:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<avm-slam install prefix> && cmake --build build
#   build/pose_subscriber_c 0 100     # domain 0, stop after 100 poses
cmake_minimum_required(VERSION 3.22)
project(avm_example_pose_subscriber_c LANGUAGES C)
find_package(CycloneDDS REQUIRED)
find_package(AvmSlamSdk 0.1 REQUIRED)  # AvmSlamSdk_IDL_DIR: the message types

# geometry_msgs.idl includes std_msgs.idl, which includes builtin_interfaces.idl.
idlc_generate(TARGET pose_types DEFAULT_EXTENSIBILITY final INCLUDES ${AvmSlamSdk_IDL_DIR}
              FILES ${AvmSlamSdk_IDL_DIR}/builtin_interfaces.idl ${AvmSlamSdk_IDL_DIR}/std_msgs.idl
                    ${AvmSlamSdk_IDL_DIR}/geometry_msgs.idl)
add_executable(pose_subscriber_c pose_subscriber.c)
target_link_libraries(pose_subscriber_c PRIVATE pose_types CycloneDDS::ddsc m)
