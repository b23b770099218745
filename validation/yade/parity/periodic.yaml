title: "parity: collision across the periodic boundary"
include: base.yaml
domain: {period_x: 10 mm}
particles:
  - {type: inline, density: 1000 kg/m^3, unit: mm, xyr: [[9.2, 0.3, 1]], velocity: [0.1 m/s, 0 m/s]}
  - {type: inline, density: 1000 kg/m^3, unit: mm, xyr: [[1.1, 0, 0.8]], velocity: [-0.1 m/s, 0.01 m/s]}
