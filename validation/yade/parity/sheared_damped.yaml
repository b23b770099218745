title: "parity: the sheared assembly with local damping 0.02 on the grains and on the free wall"
include: sheared_small.yaml
set:
  engines.newton.damping: 0.02
  engines.wall.wall_damping: 0.02
