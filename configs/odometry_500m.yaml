# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
#
# The odometry drive of docs/results.md (scripts/odometry_results.py): the default garage
# (220 x 110 m), a generated route of about 510 m, the reduced-resolution rig
# (rigs/sim_garage_small.yaml: a 677 x 816 BEV at 2.1 cm per pixel, the resolution the tests
# use), the front-end of configs/default.yaml. Swap the fusion mode or the matcher in one line:
#   avm-slam run --config configs/odometry_500m.yaml --set fusion.plugin=wheel
#   avm-slam run --config configs/odometry_500m.yaml --set frontend.matcher.plugin=
config_version: 1
seed: 1
rig:
  file: ""                 # the simulator's rig, with its calibration errors
source:
  plugin: garage_sim
  params:
    rig: rigs/sim_garage_small.yaml
    seed: 1
    streams: [bev, imu, wheels, ground_truth]
    target_length_m: 520   # [m] the generated route comes out within -4%..0% of it
    difficulty_report: false
fusion:
  plugin: imu_wheel        # wheel | imu | imu_wheel
frontend:
  flare_remover:
    plugin: specular
  segmenter:
    plugin: classical      # at its default scale 0.5 on this BEV
  matcher:
    plugin: icp_line       # icp_line | icp_point; "" = the fusion prediction alone
output:
  run_dir: runs/odometry_500m
  save_label_images_every: 0
