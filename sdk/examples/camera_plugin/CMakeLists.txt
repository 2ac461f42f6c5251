# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# An out-of-tree avm-slam plugin. Build it against an installed SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<avm-slam install prefix> && cmake --build build
#   avm-slam plugins --plugin-dir build/plugins --describe example_equidistant
cmake_minimum_required(VERSION 3.22)
project(avm_example_camera_plugin LANGUAGES CXX)
find_package(AvmSlamSdk 0.1 REQUIRED)
avm_add_plugin(example_equidistant SOURCES equidistant_camera.cpp)
