goal: [5, 0, 1]
drones:
  - position: [0, 0, 1]
sensor: {width_px: 65536, height_px: 65536}
