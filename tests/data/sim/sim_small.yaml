# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
#
# The simulator's small configuration for tests: an 80 x 50 m garage, the test rig at reduced
# resolution (sim_garage_small_rig.yaml: 320 x 240 fisheyes, a 677 x 816 BEV), every stream,
# and 6 s of the drive (3 s standing still, then moving). Keys: docs/simulator.md.
config_version: 1
seed: 3
rig:
  file: ""                       # the simulator's rig, with its calibration errors
source:
  plugin: garage_sim
  params:
    rig: sim_garage_small_rig.yaml
    seed: 3
    streams: [cameras, bev, imu, wheels, ground_truth, truth_images]
    garage_length_m: 80
    garage_width_m: 50
    target_length_m: 120
    revisit_detour_m: 60
    max_duration_s: 6
    difficulty_report: false
