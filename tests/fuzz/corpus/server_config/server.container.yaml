# flockxr-server in a container (deploy/compose.yaml): TLS on 0.0.0.0:8443, one session whose
# three drones fly in the `fleet` container (flockxr-dronesim) over DDS. Mount your own file
# at /etc/flockxr/server.container.yaml (or set FLOCKXR_CONFIG); deploy/server.yaml documents
# every key. Tokens come from the environment: FLOCKXR_PAPER_OPERATOR_TOKEN, ...
listen:
  address: 0.0.0.0
  port: 8443

tls:
  enabled: true
  self_signed: true       # or certificate_file / key_file mounted next to this file
  self_signed_names: "localhost,127.0.0.1,server"

dds:
  domain_id: -1           # FLOCKXR_DDS_DOMAIN (entrypoint) overrides
  lost_after_s: 0.5

sessions:
  - name: paper
    scenario: scenarios/fleet.yaml
