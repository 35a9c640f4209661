# The paper's scenario with its three drones over DDS (flockxr-dronesim or real drones): paper.yaml
# but for `link: dds`. The containers' default (deploy/compose.yaml).
base: paper.yaml

drones:                          # merged into paper.yaml's drones by id
  - {id: drone0, link: dds}
  - {id: drone1, link: dds}
  - {id: drone2, link: dds}
