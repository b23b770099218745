# Consolidation: 2000 disks placed at random (area fraction ~0.5) between two
# rough walls are compacted under σn = 40 MPa until they are at rest. The last
# snapshot (and the text packing written by packing_text) is the starting
# configuration every shear experiment of this family starts from:
#
#   build/bin/gouge run scenes/consolidate.yaml
#   cp out/consolidate.packing.txt scenes/packings/layer_2000.txt
title: consolidation of the 2000-disk layer under 40 MPa
include: base/layer_2000.yaml
particles:
  - type: random_disks
    group: gouge
    count: 2000
    y_range: [0.13 mm, 16.2 mm]
    distribution: uniform
    r_min: 0.075 mm
    r_max: 0.125 mm
    seed: 2026
    density: 2650 kg/m^3
    density_scale: 3.6e15
  - {type: wall_row, group: bottom_wall, y: 0 mm, radius: 0.1 mm, radius_spread: 0.3, seed: 1,
     density: 2650 kg/m^3}
  - {type: wall_row, group: top_wall, y: 16.33 mm, radius: 0.1 mm, radius_spread: 0.3, seed: 2,
     density: 2650 kg/m^3}
set:
  # A free wall under a constant load (a piston) compacts a loose packing
  # fast; the servo would creep, correcting the force through contact stiffness.
  engines.wall.normal_control: force
  engines.wall.wall_mass: 1e14 kg
  engines.wall.wall_damping: 0.5
  engines.wall.program: [{velocity: 0 m/s, duration: 45000 s}]   # hold: compaction, then rest
  engines.newton.damping: 0.3
  engines.newton.rolling: 1
  output.file: out/consolidate.h5
  output.every: 200
  output.progress: normal_stress
  output.measure:
    - {type: shear_layer}
    - {type: spin_energy}
    - {type: contact_stats}
  output.writers: [{type: packing_text}]
