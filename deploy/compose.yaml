# FlockXR in containers: flockxr-server with TLS on https://<host>:8443/ and a simulated
# fleet (flockxr-dronesim, the paper's three drones) on the DDS drone link, on compose's
# network; discovery is unicast (the entry point's FLOCKXR_DDS_PEERS): the fleet announces
# itself to `server`. Runs under Compose v2 (`docker compose`) and Debian 12's docker-compose
# 1.29 alike (hence no top-level `name:`, which 1.29 rejects: name the project with -p).
# From the repository's root:
#   docker compose -p flockxr -f deploy/compose.yaml up --build
# FLOCKXR_IMAGE names the image (default flockxr:latest), FLOCKXR_HTTPS_PORT the host's port
# (default 8443). docs/DEPLOY.md: configuration, tokens, certificates, a real drone instead of
# the fleet.
x-image: &image
  image: "${FLOCKXR_IMAGE:-flockxr:latest}"
  build:
    context: ..
    dockerfile: deploy/Dockerfile

services:
  server:
    <<: *image
    command: ["server"]
    ports: ["${FLOCKXR_HTTPS_PORT:-8443}:8443"]
    environment:
      FLOCKXR_DDS_DOMAIN: "0"
      FLOCKXR_DDS_PEERS: "localhost"   # the server learns the fleets from their announcements
      FLOCKXR_PAPER_OPERATOR_TOKEN: "${FLOCKXR_PAPER_OPERATOR_TOKEN:-}"
      FLOCKXR_PAPER_ADMIN_TOKEN: "${FLOCKXR_PAPER_ADMIN_TOKEN:-}"
    volumes:
      # The server's configuration (mount your own; certificate_file/key_file beside it).
      - ./server.container.yaml:/etc/flockxr/server.container.yaml:ro
    restart: unless-stopped

  fleet:
    <<: *image
    command: ["dronesim"]
    environment:
      FLOCKXR_DDS_DOMAIN: "0"
      FLOCKXR_DDS_PEERS: "server"
      FLOCKXR_SCENARIO: /etc/flockxr/scenarios/fleet.yaml
      FLOCKXR_FAILSAFE_TIMEOUT_S: "0.5"
    depends_on:
      server:
        condition: service_healthy
    restart: unless-stopped
