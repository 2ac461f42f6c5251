# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
#
# The tracking test drive (tests/framework/app/tracking_drive_test.cpp): the test rig at reduced
# resolution (sim_garage_small_rig.yaml: a 677 x 816 BEV, 2.1 cm per pixel) in an 80 x 50 m
# garage, the first 65 s of a route (3 s standing still, then ~150 m), the BEV, IMU, wheels and ground truth, and the front-end the demo runs:
# specular flare removal, the classical segmenter, imu_wheel fusion refined by icp_line.
config_version: 1
seed: 7
rig:
  file: ""                       # the simulator's rig, with its calibration errors
source:
  plugin: garage_sim
  params:
    rig: sim_garage_small_rig.yaml
    seed: 7
    streams: [bev, imu, wheels, ground_truth]
    garage_length_m: 80
    garage_width_m: 50
    target_length_m: 150
    revisit_detour_m: 60
    max_duration_s: 65
    difficulty_report: false
fusion:
  plugin: imu_wheel
frontend:
  flare_remover:
    plugin: specular
  segmenter:
    plugin: classical
  matcher:
    plugin: icp_line
output:
  save_label_images_every: 0
