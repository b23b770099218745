# The benchmark layer: the 2000-disk layer of scenes/base/layer_2000.yaml,
# sheared into its steady state and repeated along x to about N disks
# (make_layer.py writes the packing; run.sh sets its file, the period and the
# wall mass). Free rolling, µp 0.3, and a free top wall under 40 MPa, as in
# validation/yade/layers/layer.yaml, so that YADE and LAMMPS run the same
# thing. Nothing is measured: the run is the stepping alone.
gouge: 1
title: "benchmark: dense sheared layer"
plugins: [integrator, collider, cundall_strack, walls, packing]
domain:
  period_x: 8 mm                 # set by run.sh to the repeated layer's period
time:
  dt_safety: 0.5
run:
  steps: 1000
  threads: 1
particles:
  - type: hdf5_snapshot
    file: ../../out/bench/layer_1e3.h5   # set by run.sh
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 8e10 N/m
    ks_ratio: 1
    friction: 0.3
  - type: wall_controller
    label: wall
    normal_stress: 40 MPa
    max_normal_velocity: 1 um/s
    normal_control: force
    wall_mass: 1e14 kg            # per 8 mm of wall: run.sh scales it with the period
    wall_damping: 0.02
    thickness: 1 m
    program:
      - {velocity: 0.1 um/s, strain: 1.0}
  - type: newton
    damping: 0.02
    rolling: 1
    rolling_group: gouge
output:
  file: out/bench/layer.h5
  every: 100000000
  flush_interval: 60 s
  checkpoint_interval: 1e9 s
