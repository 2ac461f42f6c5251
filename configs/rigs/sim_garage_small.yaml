# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
#
# The garage simulator's car at reduced resolution (the tests' rig, tests/data/sim, and the
# odometry drive, configs/odometry_500m.yaml): cameras 320 x 240, the BEV
# 677 x 816 at twice the paper's metres per pixel; 24 frames/s of fisheyes, BEV and truth
# images on 2 threads (docs/simulator.md). Otherwise configs/rigs/sim_garage.yaml: four
# fisheye cameras on a typical saloon
# (wheelbase 2.8 m, track 1.6 m, body from 1.0 m behind to 3.8 m ahead of the rear axle).
# Every key is documented in docs/rig.md. Frames (DESIGN.md §5): base_link x forward, y left,
# z up, origin at the rear-axle centre on the floor; T_base_cam maps the camera's optical
# frame (z along the axis, x right, y down) into base_link. A camera heading psi (0 forward,
# 90 left) pitched down by theta has rpy_deg [-90 - theta, 0, psi - 90].
rig_version: 1
name: sim_garage_small

cameras:
  - name: front                  # grille, pitched down 35 deg
    model: kannala_brandt        # equidistant fisheye (OpenCV cv::fisheye)
    params: {fx: 82.5, fy: 82.5, cx: 159.5, cy: 119.5, k1: 0.02, k2: -0.005, k3: 0.0, k4: 0.0}
    width: 320                   # [px]
    height: 240                  # [px]
    T_base_cam: {translation: [3.7, 0.0, 0.8], rpy_deg: [-125.0, 0.0, -90.0]}
    time_offset_s: 0.0
  - name: left                   # left mirror, pitched down 45 deg
    model: kannala_brandt
    params: {fx: 82.5, fy: 82.5, cx: 159.5, cy: 119.5, k1: 0.02, k2: -0.005, k3: 0.0, k4: 0.0}
    width: 320
    height: 240
    T_base_cam: {translation: [2.0, 1.0, 1.0], rpy_deg: [-135.0, 0.0, 0.0]}
    time_offset_s: 0.0
  - name: rear                   # boot lid, pitched down 35 deg
    model: kannala_brandt
    params: {fx: 82.5, fy: 82.5, cx: 159.5, cy: 119.5, k1: 0.02, k2: -0.005, k3: 0.0, k4: 0.0}
    width: 320
    height: 240
    T_base_cam: {translation: [-1.0, 0.0, 0.9], rpy_deg: [-125.0, 0.0, 90.0]}
    time_offset_s: 0.0
  - name: right                  # right mirror, pitched down 45 deg
    model: kannala_brandt
    params: {fx: 82.5, fy: 82.5, cx: 159.5, cy: 119.5, k1: 0.02, k2: -0.005, k3: 0.0, k4: 0.0}
    width: 320
    height: 240
    T_base_cam: {translation: [2.0, -1.0, 1.0], rpy_deg: [-135.0, 0.0, 180.0]}
    time_offset_s: 0.0

bev:                             # the paper's BEV footprint (14.25 x 17.18 m) at half resolution
  width_px: 677
  height_px: 816
  metres_per_pixel: 0.021048     # [m/px]
  base_link_px: [338.0, 474.0]   # [px] the car's centre (1.4 m ahead of base_link) at the image centre

imu:
  T_base_imu: {translation: [1.4, 0.0, 0.5], rpy_deg: [0.0, 0.0, 0.0]}
  time_offset_s: 0.0

wheels:
  radii_m: [0.31, 0.31, 0.31, 0.31]   # [m] front left, front right, rear left, rear right
  ticks_per_revolution: 96
  front_track_m: 1.6
  rear_track_m: 1.6
  wheelbase_m: 2.8
  time_offset_s: 0.0
