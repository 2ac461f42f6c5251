config_version: 1
source:
  plugin: garage_sim
  params:
    duration_s: 0
    sensor: [imu]
fusion: {plugin: imu_whel}
frontend:
  matcher:
    plugin: icp
    params:
      max_iter: abc
      metric: point_to_line
      weights: [[1, 2], [3]]
  stitcher:
    plugin: lut_stitcher
    params: {K: [1, 2, 3, 4]}
  segmenter: {plugin: deeplab}
