goal: [5, 0, 1]
drones:
  - position: [0, 0, 1]
  - {id: d1, position: [0, 1, 1], yaw_deg: 90, link: dds}
world:
  boxes: [{min: [2, -1, 0], max: [3, 1, 2]}]
  cylinders: [{center: [4, 2], radius_m: 0.3}]
operator:
  steps: [{p: [1, 0, 1]}, {kind: follow_plan, duration_s: 3}]
