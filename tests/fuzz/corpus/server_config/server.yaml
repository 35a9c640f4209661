# flockxr-server configuration: `flockxr-server --config deploy/server.yaml`.
# Every key but `sessions` is optional; the values shown are the defaults.

listen:
  address: 127.0.0.1      # bind address; 0.0.0.0 inside a container
  port: 8080              # 0 picks any free port (printed at start)

tls:                      # https and wss: a headset's browser allows WebXR only on a secure origin
  enabled: false
  certificate_file: ""    # PEM chain, relative to this file ...
  key_file: ""            # ... and its PEM key
  self_signed: false      # without files: a self-signed certificate made at start (trust it once)
  self_signed_names: "localhost,127.0.0.1"   # names and addresses it is valid for

limits:                   # per client connection
  max_frame_bytes: 65536  # larger frames are refused with an Oversized error
  max_queue_bytes: 8388608  # a client whose send queue grows past this is dropped (SlowClient)
  rate_limit_per_s: 200   # frames per second a client may send ...
  rate_burst: 400         # ... with this burst; beyond: RateLimited errors
  abuse_limit: 100        # refused frames before the connection is closed

lease:                    # take_control
  stale_after_s: 2.0      # without a keep-alive for this long the lease is freed and the team holds
  status_period_s: 1.0    # every member gets the control status this often (and on every change)

dds:                      # the drone link, for scenario drones with `link: dds` (see docs/DEPLOY.md)
  domain_id: -1           # DDS domain; -1: CYCLONEDDS_URI's configuration (else 0); --dds-domain overrides
  lost_after_s: 0.5       # a drone without valid odometry this long is lost (the team goes on); it rejoins
  max_cloud_points: 200000  # larger clouds are refused and counted
  max_pose_gap_s: 0.25    # a cloud takes the odometry pose nearest its stamp, at most this far
  max_speed_mps: 100      # odometry or commands faster than this are refused as corrupt

sessions:                 # one entry per session; each has its own team, map, planner and members
  - name: paper           # clients name it in their hello
    scenario: scenarios/paper.yaml   # relative to this file: world, drones, goal, parameters
    tokens:               # the token each role must present; empty: anyone may join in that role
      operator: ""        # environment FLOCKXR_PAPER_OPERATOR_TOKEN overrides
      admin: ""           # FLOCKXR_PAPER_ADMIN_TOKEN
      spectator: ""       # FLOCKXR_PAPER_SPECTATOR_TOKEN
    geofence:             # markers and goals outside are refused (OutOfGeofence) [m]
      min: [-3.0, -5.0, 0.2]
      max: [10.0, 5.0, 3.0]
