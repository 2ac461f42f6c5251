%YAML:1.0
---
model_type: PINHOLE
camera_name: narrow
image_width: 640
image_height: 480
distortion_parameters:
   k1: -0.281
   k2: 0.071
   p1: 0.0001
   p2: -0.0002
projection_parameters:
   fx: 500.5
   fy: 499.8
   cx: 319.2
   cy: 241.7
