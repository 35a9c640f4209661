# Section IV-C's mixed team: drone0 over DDS (a real drone, or flockxr-dronesim standing in for one),
# drone1 and drone2 simulated in the server; paper.yaml but for `link: dds`.
base: paper.yaml

drones:                          # merged into paper.yaml's drones by id
  - {id: drone0, link: dds}
