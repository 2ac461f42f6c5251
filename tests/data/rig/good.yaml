# A small valid rig: two pinhole cameras, IMU, wheels, a tool frame.
rig_version: 1
name: test_car
cameras:
  - name: front
    model: pinhole
    params: {fx: 400, fy: 400, cx: 319.5, cy: 239.5}
    width: 640
    height: 480
    T_base_cam: {translation: [3.7, 0.0, 0.8], rpy_deg: [-125.0, 0.0, -90.0]}
    time_offset_s: 0.01
  - name: rear
    model: pinhole
    params: {fx: 400, fy: 400, cx: 319.5, cy: 239.5, width: 640}
    width: 640
    height: 480
    T_base_cam:
      matrix:
        - [0, 1, 0, -1.0]
        - [-1, 0, 0, 0]
        - [0, 0, 1, 0.9]
        - [0, 0, 0, 1]
bev:
  width_px: 1354
  height_px: 1632
  metres_per_pixel: 0.010524
  base_link_px: [676.5, 948.5]
imu:
  T_base_imu: {translation: [1.4, 0, 0.5]}
wheels:
  radii_m: [0.31, 0.31, 0.3, 0.3]
  ticks_per_revolution: 96
  front_track_m: 1.6
  rear_track_m: 1.55
  wheelbase_m: 2.8
  time_offset_s: -0.005
T_base_vehicle: {matrix: [1, 0, 0, 1.4, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}
