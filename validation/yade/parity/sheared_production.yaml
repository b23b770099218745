# The production path of scenes/morgan2002/ on the small assembly: the servo,
# local damping 0.02, and the grains' rotations blocked (rolling 0 in the
# gouge group only; the walls' disks are blocked anyway).
title: "parity: the sheared assembly as the Morgan scenes run it (servo, damping 0.02, rotations blocked)"
include: sheared_small.yaml
set:
  engines.wall.normal_control: servo
  engines.wall.max_normal_velocity: 2 m/s
  engines.newton.damping: 0.02
  engines.newton.rolling: 0
  engines.newton.rolling_group: gouge
