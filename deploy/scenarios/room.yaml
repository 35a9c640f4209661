# A room of your own: an example of every kind of shape a scenario's world holds (the floor,
# boxes, cylinders standing on the floor and cylinders that hang from the ceiling), with the
# paper's parameters. Fly it with `./scripts/demo.sh --scenario deploy/scenarios/room.yaml`
# (the server's session is named `room`, after `name:`), or compare the two conditions on it
# with `flockxr-study --scenario deploy/scenarios/room.yaml --seeds 3 --out out/room`.
# Every key, its unit and its default: docs/SCENARIOS.md. Units: metres, seconds, degrees.
#
# `base:` starts from paper.yaml (a path relative to this file, not to the working directory):
# its tuned parameters stay, and the keys below replace its world, goal and drones. Its
# operator script, made for paper's two columns, is dropped with `steps: ~`: without steps the
# operator is the operator model (flockxr-client --script, flockxr-experiment, flockxr-study),
# which follows the plan and suggests the route of largest clearance in this room.
base: paper.yaml
name: room

goal: [6.0, 1.2, 1.0]            # across the room, behind the sofa [m]

drones:                          # by id: drone0..2 replace paper's drones of the same ids
  - {id: drone0, position: [0.87, 0.0, 1.0], yaw_deg: 0}
  - {id: drone1, position: [-0.43, 0.75, 1.0], yaw_deg: 0}
  - {id: drone2, position: [-0.43, -0.75, 1.0], yaw_deg: 0}

world:                           # replaces paper's world as a whole
  floor: true                    # a ground plane at z = 0 (the depth cameras see it)
  boxes:                         # axis-aligned boxes: opposite corners [m]
    - {min: [-1.5, -3.0, 0.0], max: [7.5, -2.8, 2.6]}    # the walls, 0.2 m thick, 2.6 m high
    - {min: [-1.5, 3.3, 0.0], max: [7.5, 3.5, 2.6]}
    - {min: [-1.7, -3.0, 0.0], max: [-1.5, 3.5, 2.6]}
    - {min: [7.5, -3.0, 0.0], max: [7.7, 3.5, 2.6]}
    - {min: [3.4, 0.2, 0.0], max: [4.2, 2.4, 0.9]}      # a sofa across the way to the goal
    - {min: [5.6, -2.8, 0.0], max: [6.2, -1.6, 1.8]}    # a shelf against the wall
  cylinders:                     # upright cylinders: centre [x, y], radius, from z_min_m to z_max_m
    - {center: [2.2, -0.6], radius_m: 0.25}              # a pillar (z_min_m 0 and z_max_m 3 by default)
    - {center: [2.4, 1.6], radius_m: 0.35, z_max_m: 1.1} # a round table
    - {center: [4.8, -0.4], radius_m: 0.3, z_min_m: 1.5, z_max_m: 2.6}   # a lamp hanging from the ceiling

operator:
  steps: ~                       # no script: the operator model
