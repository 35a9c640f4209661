# The scenario of the paper's experiment (Section IV): three drones, two obstacles with a gap
# on the straight line to the goal G = [5.5, -0.1] m, perception 3 m at 0.2 m voxels,
# replanning every 2 s, the loop at 50 Hz. Units: metres, seconds, newtons, degrees.
# Every key is optional except goal and drones; omitted keys keep the documented defaults
# (docs/SCENARIOS.md: every key with its unit, default and an example).
# Another scenario can derive from this one (room.yaml, fleet.yaml, mixed.yaml): `base: paper.yaml`
# (relative to the deriving file's directory) and only the keys that differ. Mappings merge key by key, any other value (lists too) replaces the base's,
# `drones` entries merge into the base's drone with the same id (new ids are appended); see
# actors/sim/scenario/scenario_base.hpp.
name: paper

goal: [5.5, -0.1, 1.0]          # final goal G at flight height [m]

drones:                          # an equilateral triangle of side 1.5 m (= d_ref) around the origin
                                 # link: sim (default: simulated in the server) or dds (over DDS)
  - {id: drone0, position: [0.87, 0.0, 1.0], yaw_deg: 0}
  - {id: drone1, position: [-0.43, 0.75, 1.0], yaw_deg: 0}
  - {id: drone2, position: [-0.43, -0.75, 1.0], yaw_deg: 0}

world:                           # the true geometry; the drones see it only through their sensors
  floor: true
  boxes:                         # two columns with a 1.6 m gap around the straight line to G
    - {min: [2.4, 0.7, 0.0], max: [3.0, 1.5, 2.5]}
    - {min: [2.4, -1.7, 0.0], max: [3.0, -0.9, 2.5]}

loop:
  control_rate_hz: 50            # team loop
  replan_period_s: 2.0           # the paper replans every two seconds (Section III-B) ...
  # ... and only then: early replans on a turn or change of the pull (0 = off) re-anchor a
  # baseline plan, which ignores the pull, on the dragged team four times a second, so the
  # baseline followed the operator round the column (docs/EXPERIMENT.md, cause 1).
  replan_force_angle_deg: 0
  replan_force_change_n: 0
  replan_from_team_m: 1.0        # replans start on the plan at p_r unless the team is this far off it
  max_duration_s: 150
  goal_tolerance_m: 0.5

map:
  resolution_m: 0.2
  max_range_m: 3.0

planner:                         # Section IV-B
  horizon_m: 3.0
  primitive_duration_s: 1.3
  control: acceleration          # or jerk
  input_levels: 3
  v_max_mps: 0.6
  a_max_mps2: 0.3
  rho: 1.5
  rho_c: 0.05
  rho_usr: 35.0                  # 0 switches J_usr off (the baseline)
  tau_s: 0.8
  goal_tolerance_m: 0.5
  robot_radius_m: 0.5            # the barycentre keeps this clear: room for the team around it;
                                 # along a plan eq. 3 does not hold p_c back within this of it
  z_min_m: 0.6                   # an altitude band the drones' cameras observe
  z_max_m: 1.4
  unknown_is_free: true
  max_expansions: 5000
  max_time_ms: 100               # the server's wall-clock budget; offline runs (experiment, study) use max_expansions only

admittance:                      # eq. 4; p_c = p_r + e, M e'' + D e' + K e = F_usr + F_rep
  mass_kg: 2.0
  stiffness_n_per_m: 8.0
  damping_min_n_s_per_m: 6.0     # along the plan ...
  damping_max_n_s_per_m: 40.0    # ... and when pulled across or back (the predecessor used 1 .. 50)
  max_speed_mps: 0.6             # p_c's speed: the plans' v_max
  max_accel_mps2: 1.0            # p_c's acceleration, below the team's 1.5 (room for the formation)
  max_offset_m: 1.0             # the pull moves p_c at most this far off the plan

user_force:                      # F_usr = Kp (p_u - p_bar) + Kd (v_u - v_bar), a pull toward the marker
  kp_n_per_m: 6.0
  kd_n_s_per_m: 1.0
  max_force_n: 10.0

repulsion:                       # eq. 3: F_rep on the migration point, and the profile of the planner's J_c
  max_force_n: 25.0              # F_s
  decay_per_m: 0.55              # lambda
  horizon_m: 3.0                 # h
  aggregation: nearest_per_direction
  ground_height_m: 0.3           # floor voxels (centres below this) push nobody

agent_repulsion:                 # F_rep,i of eq. 5 on each drone: the same law, shorter and weaker
  max_force_n: 3.0
  decay_per_m: 0.55
  horizon_m: 1.0
  aggregation: nearest_per_direction
  ground_height_m: 0.3

team:                            # eq. 5-6, Section IV-B
  desired_distance_m: 1.5
  interaction_radius_m: 5.0
  cohesion_gain: 1.0
  consensus_gain: 0.3
  tracking_kp: 2.0
  tracking_kv: 1.5
  sigma_epsilon: 0.08
  bump_h: 0.1
  max_accel_mps2: 1.5
  max_speed_mps: 0.8
  agent_mass_kg: 1.5
  obstacle_standoff_m: 0.2       # no command approaches a known voxel faster than it can stop this far from it
  standoff_brake_mps2: 0.75      # ... braking at this (at most max_accel_mps2; the rest is for obstacles seen late)
  drone_radius_m: 0.15           # one drone's body with its propellers [m] (a compact 1.5 kg quadrotor, the paper's class)
  separation_margin_m: 0.1       # room between two bodies [m]: no two drones closer than 2 x 0.15 + 0.1 = 0.4 m, centre to centre
  separation_tracking_m: 0.05    # the team law keeps the commands 0.05 m more apart: room for the drones' tracking error [m]

dynamics:                        # each drone's own flight controller and response
  position_gain: 4.0
  velocity_gain: 3.0
  response_time_s: 0.15
  max_accel_mps2: 4.0
  max_speed_mps: 1.5

sensor:                          # D455-like depth camera, 160 x 120 rays, 3 m
  horizontal_fov_deg: 87
  vertical_fov_deg: 58
  width_px: 160
  height_px: 120
  max_range_m: 3.0
  range_noise_m: 0.01
  rate_hz: 10

operator:                        # the scripted operator of Fig. 3
  start_delay_s: 2.0
  # The marker waits when it is this far ahead of the team [m]. The paper's baseline operator
  # "applies larger pulls" to get the team through the gap (Section IV-D): at the gap's mouth
  # F_rep on p_c (eq. 3, F_s 25 N) is ~7.6 N, more than Kp x 1.2 m = 7.2 N (cause 2).
  leash_m: 2.0
  suggestion:                    # the operator model of flockxr-study (both conditions), not the steps below
    within_m: 1.25               # its moment: the barycentre's true clearance first falls below this [m]
    ahead_m: 2.5                 # it sends the marker to the safer route's point this far ahead of the team [m]
    clearance_m: 1.0             # the safer route keeps this clearance where the scene allows it [m]
  lead:                          # when the operator model leads the marker along the true route to the goal
                                 # (the shortest keeping planner.robot_radius_m, roomier where the scene allows)
    stall_s: 6.0                 # it leads when the team made less than stall_m of progress along that route
    stall_m: 0.5                 #   in the last stall_s of following [s, m] ...
    away_s: 1.0                  # ... or the offered plan headed away from the goal along it for away_s [s];
    release_m: 1.0               # it lets go after release_m of progress once the plan heads on for away_s [m]
    ahead_m: 2.5                 # while leading, the marker goes to the route's point this far ahead [m]
  steps:
    # t ~ 2-8 s: drags the team along the plan the planner offers
    - {kind: follow_plan, lead_m: 1.5, speed_mps: 0.4, duration_s: 6.0}
    # then suggests a safer way, round the left obstacle (the paper's t = 15 s)
    - {kind: waypoint, p: [2.0, 2.2, 1.0], speed_mps: 0.5, hold_s: 2.0, duration_s: 6.0}
    # and from then on follows whatever plan the planner now offers, to the goal
    - {kind: follow_plan, lead_m: 1.5, speed_mps: 0.4}
