# Three mistakes: a wrong type, a misspelt key, a value out of range.
config_version: 1
seed: abc
runtime:
  stric: true
frontend:
  keyframe:
    max_rotation_deg: 270
