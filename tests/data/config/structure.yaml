config_version: 1
seed: 1
seed: 2
init: 5
backend:
  submap: [1, 2]
  loop_detector:
    plugin: ""
    params: {min_score: 0.5}
outputs: {}
rig:
  file: no_such_rig.yaml
