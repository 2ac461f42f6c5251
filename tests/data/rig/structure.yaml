name: no version
cameras: []
bev: {width_px: 1354, metres_per_pixel: 0.01, resolution: 2}
wheels:
  radii_m: [0.3, 0.3]
extra: 1
