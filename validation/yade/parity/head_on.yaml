title: "parity: two disks colliding head on"
include: base.yaml
particles:
  - {type: inline, density: 1000 kg/m^3, unit: mm, xyr: [[0, 0, 1]], velocity: [0.1 m/s, 0 m/s]}
  - {type: inline, density: 1000 kg/m^3, unit: mm, xyr: [[2.05, 0, 1]], velocity: [-0.1 m/s, 0 m/s]}
