# The sheared layer of scenes/shear_basic.yaml made reproducible in YADE: the
# top wall is a free rigid body (mass wall_mass) under a constant normal load,
# as YADE does with a clump and a ForceEngine (gouge's servo has no YADE
# counterpart in the translator), and the wall's damping equals the grains'.
title: "YADE cross-check: 2000-disk layer, free top wall under 40 MPa"
include: ../../../scenes/shear_basic.yaml
set:
  engines.wall.normal_control: force
  engines.wall.wall_mass: 1e14 kg
  engines.wall.wall_damping: 0.02
  engines.wall.program: [{velocity: 0.1 um/s, strain: 0.3}]
  output.file: out/validation/yade/layers/layer.h5
  output.writers: []
  output.snapshot_every: 0
