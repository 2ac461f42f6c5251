%YAML:1.0
---
model_type: KANNALA_BRANDT
camera_name: rear
image_width: 1280
image_height: 960
projection_parameters:
   k2: 0.0518
   k3: -0.0097
   k4: 0.0021
   k5: -0.0003
   mu: 329.7
   mv: 330.1
   u0: 638.9
   v0: 480.6
