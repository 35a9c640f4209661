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
  max_refused_hellos: 5   # refused hellos (wrong token, closed role, unknown session) before the close
  hello_timeout_s: 5.0    # [s] an upgraded connection that has not joined by then is closed (Unauthorized)
  frame_timeout_s: 5.0    # [s] a frame must arrive whole within this of its first bytes (else SlowClient, closed)
  request_timeout_s: 10.0 # [s] for the TLS handshake and for the HTTP request, header and body
  max_connections: 512    # WebSocket connections in all; an upgrade beyond gets HTTP 503 (0: no cap)
  max_connections_per_address: 128 # ... from one remote address: one NAT may hide a classroom, and load
                                   # tests run on loopback; lower it where every client has its own
  max_request_header_bytes: 8192   # a larger HTTP request header gets 431
  max_request_body_bytes: 16384    # a larger HTTP request body gets 413

web:
  root: ""                # the built web client to serve; empty: the build's webxr/dist (--web-root overrides)
  allowed_origins: []     # pages elsewhere that may open /ws, e.g. ["https://lab.example.org:8443"];
                          # always allowed: no Origin (programs), this server's own, localhost/127.0.0.1

lease:                    # take_control
  stale_after_s: 2.0      # without a keep-alive for this long the lease is freed and the team holds
  status_period_s: 1.0    # every member gets the control status this often (and on every change)
  takeover_timeout_s: 10.0  # a takeover request the holder does not answer lapses (TakeoverTimedOut)

dds:                      # the drone link, for scenario drones with `link: dds` (see docs/DEPLOY.md)
  domain_id: -1           # DDS domain; -1: CYCLONEDDS_URI's configuration (else 0); --dds-domain overrides
  lost_after_s: 0.5       # a drone without valid odometry this long is lost (the team goes on); it rejoins
  max_cloud_points: 200000  # larger clouds are refused and counted
  max_pose_gap_s: 0.25    # a cloud takes the odometry pose nearest its stamp, at most this far
  max_speed_mps: 100      # odometry or commands faster than this are refused as corrupt
  multicast_discovery: false  # true: SPDP multicast added to CYCLONEDDS_URI's configuration, so that stock
                          # ROS 2 drones find the server unaided (trusted networks only; docs/DEPLOY.md)
  peers: []               # unicast discovery: the drones' host names or addresses, added to CYCLONEDDS_URI's

sessions:                 # one entry per session; each has its own team, map, planner and members
  - name: paper           # clients name it in their hello
    scenario: scenarios/paper.yaml   # relative to this file: world, drones, goal, parameters
    tokens:               # the token each role must present. None at all: every role is open;
                          # once any role has one, the roles without a token are closed ...
      operator: ""        # environment FLOCKXR_PAPER_OPERATOR_TOKEN overrides
      admin: ""           # FLOCKXR_PAPER_ADMIN_TOKEN
      spectator: ""       # FLOCKXR_PAPER_SPECTATOR_TOKEN
    open: []              # ... unless listed here, e.g. [spectator]; the server prints the open roles at start
    geofence:             # markers and goals outside are refused (OutOfGeofence) [m]
      min: [-3.0, -5.0, 0.2]
      max: [10.0, 5.0, 3.0]
    record:               # record every run of this session (MCAP; `--record DIR` turns it on for all)
      enabled: false      # true: one file per run, <directory>/<session>_<UTC start>.mcap
      directory: recordings   # relative to this file
      max_size_mb: 4096   # the recording stops (file complete, session going on) at this size [MiB]
      compression: zstd   # zstd, lz4 or none (chunks of at most 1 s: what a kill -9 can lose)
      snapshot_period_s: 10   # a map snapshot this often [s]: a replay's seek starts from the last one
