# Constant-velocity shear of the Morgan (2002) layer with log-time contact
# healing (Figures 2-7): the base layer (base.yaml: mu_p 0.3, no rolling,
# kappa 1e4, I ~ 1e-3 at 0.1 um/s) with the healing updater after the
# contact law, mu = mu0 + b ln(t / t0), t the contact's duration: its age
# since it formed (reset: never), as the paper "tracks contact duration".
# reset: sliding (the engine's default) instead restarts the age at every
# slip; docs/reproduction.md compares the two. b = 0 is the no-healing
# control: the same engines and the same code path, mu = mu0.
#
# The experiments set the velocity and the density scale (fixed inertia:
# density_scale = 3.6e15 (0.1 um/s / V)^2) from their sweep files
# (validation/morgan2002/fig3_slide.yaml and the branches from it).
title: Morgan (2002) layer, mu0 0.3 with contact healing b 0.01 (b 0 = control)
include: base.yaml
plugins: [integrator, collider, cundall_strack, contact_memory, walls, packing, layer_measurements, basic_measurements]
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 4e11 N/m            # kappa = 1e4
    ks_ratio: 1
    friction: 0.3           # unused: contact_healing sets mu per contact
  - type: contact_healing   # after the law (it needs this step's slip), before the walls and the integrator
    mu0: 0.3
    b: 0.01
    t0: 1 s
    reset: never            # the age counts from contact formation
  - type: wall_controller
    label: wall
    normal_stress: 40 MPa
    max_normal_velocity: 1 um/s
    thickness: 1 m
    program:
      - {velocity: 0.1 um/s, strain: 1.38}
  - type: newton
    damping: 0.02
    rolling: 0              # Morgan's 0 % rolling: rotations fixed
    rolling_group: gouge
set:
  output.every: 200
  output.snapshot_every: 78400     # ~0.1 strain at every velocity of the fixed-inertia family
  output.measure:
    - {type: shear_layer}
    - {type: contact_stats}
    - {type: spin_energy}
    - {type: velocity_profile}
    - {type: energy_balance}
    - {type: contact_average, columns: [age, mu]}
    - {type: quantity, names: [wall.displacement, wall.normal_velocity, wall.segment, newton.damping_dissipation]}
