# Three mistakes: two cameras with one name, a negative radius, a time offset out of bounds.
rig_version: 1
cameras:
  - name: front
    model: pinhole
    width: 640
    height: 480
    T_base_cam: {translation: [3.7, 0, 0.8]}
  - name: front
    model: pinhole
    width: 640
    height: 480
    T_base_cam: {translation: [-1, 0, 0.9]}
    time_offset_s: 2.5
wheels:
  radii_m: [0.31, -0.31, 0.3, 0.3]
  ticks_per_revolution: 96
  front_track_m: 1.6
  rear_track_m: 1.6
  wheelbase_m: 2.8
