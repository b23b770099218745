# The restart matrix's flat-wall case: 600 disks settling under gravity onto
# a flat frictional floor between two flat side walls (the law's disk-wall
# path), with rolling free.
plugins: [integrator, collider, cundall_strack, body_force, packing, basic_measurements]
domain:
  flat_walls:
    - {name: floor, point: [0 m, 0 m], normal: [0, 1]}
    - {name: left, point: [0 m, 0 m], normal: [1, 0]}
    - {name: right, point: [20 mm, 0 m], normal: [-1, 0]}
time:
  dt_safety: 0.3
particles:
  - {type: random_disks, count: 600, x_range: [0 mm, 20 mm], y_range: [0 mm, 30 mm], r_min: 0.3 mm, r_max: 0.5 mm,
     seed: 7, density: 2650 kg/m^3}
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 1e6 N/m
    friction: 0.5
  - type: body_force
    acceleration: [0 m/s^2, -9.81 m/s^2]
  - type: newton
    damping: 0.05
run:
  steps: 6000
output:
  file: flat_walls.h5
  every: 50
  measure:
    - type: kinetic_energy
