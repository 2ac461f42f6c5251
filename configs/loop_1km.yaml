# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
#
# A paper-scale drive for the back-end and the ablation: the default garage (220 x 110 m),
# a generated route of at least 1 km with three revisits after long detours, the AVM's BEV
# stream at 10 Hz. Everything else as configs/default.yaml; keys: docs/configuration.md and
# docs/simulator.md. Run: avm-slam run --config configs/loop_1km.yaml
# (or write it to disk: avm-slam simulate --config configs/loop_1km.yaml --out DIR).
config_version: 1
seed: 1
rig:
  file: ""                 # the simulator's rig, with its calibration errors
source:
  plugin: garage_sim
  params:
    rig: rigs/sim_garage.yaml
    seed: 1
    streams: [bev, imu, wheels, ground_truth, truth_images]
    target_length_m: 1050  # [m] the generated route comes out within -4%..0% of it
    revisits: 3
    revisit_detour_m: 250
