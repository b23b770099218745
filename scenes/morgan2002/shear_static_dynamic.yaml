# The Morgan (2002) layer with the paper's option 1 for contact friction:
# static friction while a contact sticks, dropping at once to a dynamic
# friction when it slips, and back to static when it sticks again. No time
# dependence: the comparison for log-time healing (shear.yaml).
#
# µd = 0.3 is the healing law's µ0; µs = 0.4 is about the strength a b = 0.01
# contact reaches after 10^4 s (0.3 + 0.01 ln 1e4 = 0.39), here recovered at
# once. The sweeps set the velocity and the density scale
# (validation/morgan2002/variant_static_dynamic_*.yaml).
title: Morgan (2002) layer, static/dynamic friction mu_s 0.4, mu_d 0.3
include: base.yaml
plugins: [integrator, collider, cundall_strack, contact_memory, walls, packing, layer_measurements, basic_measurements]
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 4e11 N/m            # kappa = 1e4
    ks_ratio: 1
    friction: 0.3           # unused: static_dynamic_friction sets mu and mu_slide per contact
  - type: static_dynamic_friction
    mu_static: 0.4
    mu_dynamic: 0.3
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
    - {type: contact_average, columns: [mu]}
    - {type: quantity, names: [wall.displacement, wall.normal_velocity, wall.segment, newton.damping_dissipation]}
