# Every kind of key given, for the round trip and the typed conversion tests.
config_version: 1
seed: 42
plugin_dirs: [plugins, /opt/avm/plugins]
rig:
  file: ../rig/good.yaml
  overrides:
    cameras.front.params.fx: 401.0
    bev.base_link_px: [600, 900]
source:
  plugin: garage_sim
  params: {duration_s: 2, map_file: maps/level1.yaml}
runtime: {mode: realtime, strict: true, realtime_rate: 2}
fusion:
  plugin: imu_wheel
  params: {gyro_noise: 0.0002}
frontend:
  stitcher:
    plugin: lut_stitcher
    params:
      K: [400, 0, 320, 0, 400, 240, 0, 0, 1]
  matcher:
    plugin: icp
    params:
      max_iter: 50
      weights: [[1, 0.5], [2, 0.25]]
      metric: point_to_plane
  keyframe: {min_difference: 0.25}
backend:
  loop_detector: {plugin: spq}
  pose_graph: {mode: se3}
output:
  run_dir: /tmp/avm-runs/full
  dds: {enabled: true, domain_id: 7}
classes:
  - {id: 0, name: background, spq_weight: 0}
  - {id: 1, name: "lane line", spq_weight: 2.5}
  - {id: 9, name: "yes"}
