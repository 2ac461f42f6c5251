# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
#
# The paper's loop-closure ablation ("sim. AVP-SLAM"): the demo with the ordinary loop
# detector instead of SPQ. Needs the `ordinary` loop_detector plugin (the loop-closure issue).
config_version: 1
rig:
  file: rigs/sim_garage.yaml
backend:
  loop_detector:
    plugin: ordinary       # ordinary | spq
    params: {}             # its declared defaults
output:
  run_dir: runs/ablation_ordinary_loops
