title: "parity: oblique collision of unequal disks with friction and spin"
include: base.yaml
particles:
  - {type: inline, density: 1000 kg/m^3, unit: mm, xyr: [[0, 0, 1]], velocity: [0.3 m/s, 0.05 m/s], omega: 50 rad/s}
  - {type: inline, density: 2650 kg/m^3, unit: mm, xyr: [[1.9, 0.8, 0.7]], velocity: [-0.3 m/s, 0 m/s]}
