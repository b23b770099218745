# Consolidation of one Morgan-family packing: ~2250 disks placed at random
# between rough walls, compacted under 40 MPa by a free wall (a piston) with
# strong damping and free rotation, then left to rest. Three seeds give the
# three independently consolidated packings every statistic rests on (seeds
# 4-6 three more, for the hold test: more_packings_*.yaml):
#
#   for s in 1 2 3; do
#     build/bin/gouge run scenes/morgan2002/consolidate.yaml --set particles.0.seed=$s \
#       -o out/morgan2002/consolidate_seed$s.h5
#     cp out/morgan2002/consolidate_seed$s.packing.txt scenes/morgan2002/packings/seed$s.txt
#   done
title: Morgan-family consolidation, ~2250 disks, 10 mm period, 40 MPa
include: base.yaml
particles:
  - type: random_disks
    group: gouge
    count: 2250
    y_range: [0.13 mm, 14.6 mm]
    distribution: uniform
    r_min: 0.075 mm
    r_max: 0.125 mm
    seed: 1
    density: 2650 kg/m^3
    density_scale: 3.6e15
  - {type: wall_row, group: bottom_wall, y: 0 mm, radius: 0.1 mm, radius_spread: 0.3, seed: 1,
     density: 2650 kg/m^3}
  - {type: wall_row, group: top_wall, y: 14.73 mm, radius: 0.1 mm, radius_spread: 0.3, seed: 2,
     density: 2650 kg/m^3}
set:
  engines.wall.normal_control: force
  engines.wall.wall_mass: 1e14 kg
  engines.wall.wall_damping: 0.5
  engines.wall.program: [{velocity: 0 m/s, duration: 45000 s}]
  engines.newton.damping: 0.3
  engines.newton.rolling: 1
  output.file: out/morgan2002/consolidate.h5
  output.every: 200
  output.progress: normal_stress
  output.measure:
    - {type: shear_layer}
    - {type: spin_energy}
    - {type: contact_stats}
  output.writers: [{type: packing_text}]
