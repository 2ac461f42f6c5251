# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
#
# The demo paced in real time and published over Cyclone DDS, for watching a run live
# (docs/configuration.md documents every key; absent keys take their defaults).
config_version: 1
rig:
  file: rigs/sim_garage.yaml   # the simulated car
runtime:
  mode: realtime           # paced by the steady clock
  realtime_rate: 1.0       # 1.0 = real time
output:
  run_dir: runs/realtime   # relative to the working folder
  dds:
    enabled: true          # publish pose, odometry, tf, status and map
    domain_id: 0
