%YAML:1.0
---
model_type: MEI
camera_name: left
image_width: 1280
image_height: 960
mirror_parameters:
   xi: 1.4325
distortion_parameters:
   k1: -0.2381
   k2: 0.0493
   p1: 0.00021
   p2: -0.00013
projection_parameters:
   gamma1: 712.31
   gamma2: 711.94
   u0: 640.8
   v0: 481.2
