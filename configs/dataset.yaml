# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
#
# A run on a dataset written by `avm-slam simulate` or converted from a recording
# (docs/dataset.md): avm-slam run --config configs/dataset.yaml --set source.params.path=DIR
# Everything else as configs/default.yaml; keys: docs/configuration.md.
config_version: 1
seed: 1
rig:
  file: ""                 # the dataset's rig.yaml
source:
  plugin: dataset
  params:
    path: ""               # the dataset folder (holds dataset.yaml); set it with --set
    truth: true            # also stream the ground truth in truth/
