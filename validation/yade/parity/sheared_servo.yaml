title: "parity: the sheared assembly with the top wall under gouge's servo (YADE: a PyRunner with the same law)"
include: sheared_small.yaml
set:
  engines.wall.normal_control: servo
  engines.wall.max_normal_velocity: 2 m/s
