title: "parity: 30 disks sheared between rough walls (chaotic: for the round-off horizon)"
include: base.yaml
plugins: [integrator, collider, cundall_strack, walls, packing]
domain: {period_x: 3 mm}
time: {dt: 0.2 us}
particles:
  - {type: wall_row, group: bottom_wall, y: 0 mm, radius: 0.15 mm, radius_spread: 0.2, seed: 1, density: 1000 kg/m^3}
  - {type: wall_row, group: top_wall, y: 2.6 mm, radius: 0.15 mm, radius_spread: 0.2, seed: 2, density: 1000 kg/m^3}
  - type: random_disks
    count: 30
    y_range: [0.2 mm, 2.4 mm]
    r_min: 0.12 mm
    r_max: 0.2 mm
    seed: 5
    density: 1000 kg/m^3
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 1e5 N/m
    ks_ratio: 0.25
    friction: 0.5
    yade_friction_angle: true
  - type: wall_controller
    label: wall
    normal_stress: 2 kPa
    normal_control: force
    wall_mass: 1e-4 kg
    wall_damping: 0
    program: [{velocity: 0.2 m/s, duration: 1 s}]
    stop_at_end: false
  - type: newton
    damping: 0
run: {steps: 30000}
