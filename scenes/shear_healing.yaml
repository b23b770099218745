# The 2000-disk layer of shear_basic.yaml with contact healing: friction at a
# contact grows as µ = µ0 + b ln(t/t0) with the time t it has been stuck, and
# drops back to µ0 when it slips. Same starting packing, same walls, same
# loading as shear_basic: the difference is the contact memory alone.
#
#   build/bin/gouge run scenes/shear_healing.yaml
title: 2000-disk layer with log-time contact healing (mu0 0.3, b 0.01, t0 1 s)
include: base/layer_2000.yaml
plugins: [integrator, collider, cundall_strack, contact_memory, walls, packing, layer_measurements, basic_measurements]
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 8e10 N/m
    ks_ratio: 1
    friction: 0.3          # unused: contact_healing sets µ per contact
  - type: contact_healing  # the healing updater: after the law, before the walls and the integrator
    mu0: 0.3
    b: 0.01
    t0: 1 s
  - type: wall_controller
    label: wall
    normal_stress: 40 MPa
    max_normal_velocity: 1 um/s
    servo_gain: 1
    thickness: 1 m
    program:
      - {velocity: 0.1 um/s, strain: 1.0}
  - type: newton
    damping: 0.02
    rolling: 0
    rolling_group: gouge
set:
  output.file: out/shear_healing.h5
  output.measure:
    - {type: shear_layer}
    - {type: contact_stats}
    - {type: spin_energy}
    - {type: energy_balance}
    - {type: contact_average, columns: [age, mu]}
    - {type: quantity, names: [wall.displacement, wall.segment]}
