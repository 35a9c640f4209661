listen: {address: 127.0.0.1, port: 0}
sessions:
  - name: lab
    scenario: scenarios/paper.yaml
    tokens: {operator: op, admin: ad}
    geofence: {min: [-5, -5, 0], max: [5, 5, 3]}
