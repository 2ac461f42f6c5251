%YAML:1.0
---
model_type: MEI
image_width: 1280
mirror_parameters:
   xi: wide
distortion_parameters:
   k1: -0.2381
   k2: 0.0493
   p1: 0.00021
projection_parameters:
   gamma1: 712.31
   gamma2: 711.94
   u0: 640.8
   v0: 481.2
