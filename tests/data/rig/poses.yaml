rig_version: 1
cameras:
  - name: skewed
    model: pinhole
    width: 640
    height: 480
    T_base_cam:
      matrix: [[1, 0.1, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
  - name: mirrored
    model: pinhole
    width: 640
    height: 480
    T_base_cam: {matrix: [-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}
  - name: both
    model: pinhole
    width: 640
    height: 480
    T_base_cam: {translation: [0, 0, 1], matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}
  - name: short
    model: pinhole
    width: 640
    height: 480
    T_base_cam: {translation: [0, 1], rpy_deg: [0, 0, "90"]}
imu:
  T_base_imu: {matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1]}
bev:
  base_link_px: [676.5, 2000]
