%YAML:1.0
---
# Front camera of a surround-view rig, as written by a cv::fisheye calibration tool:
# intrinsics, the undistortion scale/shift that define the "undistorted image", and the
# homography from that image to the BEV (paper Eq. 1).
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 331.25, 0., 641.5, 0., 330.75, 478.25, 0., 0., 1. ]
dist_coeffs: !!opencv-matrix
   rows: 4
   cols: 1
   dt: d
   data: [ 0.0521, -0.0103, 0.00204, -0.00031 ]
resolution: !!opencv-matrix
   rows: 2
   cols: 1
   dt: i
   data: [ 1280, 960 ]
scale_xy: !!opencv-matrix
   rows: 2
   cols: 1
   dt: f
   data: [ 0.75, 0.8 ]
shift_xy: !!opencv-matrix
   rows: 2
   cols: 1
   dt: f
   data: [ -150., -100. ]
project_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ -0.512, -1.734, 986.1, 0.0213, -1.102, 612.4, 0.00003, -0.00271, 1. ]
