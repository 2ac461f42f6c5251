# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
#
# `avm-slam simulate` tests: one second of test_sensor_source (tests/plugins, folder runtime/,
# given with --plugin-dir) with every optional stream: 11 frames of four 8×8 camera images,
# a 24×20 BEV and truth images, IMU at 200 Hz, wheels at 50 Hz, ground truth at 50 Hz.
config_version: 1
seed: 5
source:
  plugin: test_sensor_source
  params:
    duration_s: 1.0
    bev: true
    truth_images: true
    truth_rate_hz: 50.0
    camera_stagger_us: 250.0
    rig: true
    truth_files: true
