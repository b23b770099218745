title: "parity: a disk thrown along a row of fixed disks under gravity (slides, then rolls)"
include: base.yaml
particles:
  - {type: inline, group: floor, density: 1000 kg/m^3, unit: mm, blocked_dofs: xyZ,
     xyr: [[0, 0, 0.5], [1, 0, 0.5], [2, 0, 0.5], [3, 0, 0.5], [4, 0, 0.5], [5, 0, 0.5]]}
  - {type: inline, group: disk, density: 1000 kg/m^3, unit: mm, xyr: [[1.2, 1.12, 0.65]], velocity: [0.05 m/s, 0 m/s]}
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 1e5 N/m
    ks_ratio: 0.25
    friction: 0.5
    yade_friction_angle: true
  - type: body_force
    acceleration: [0 m/s^2, -9.81 m/s^2]
    group: disk
  - type: newton
    damping: 0
run: {steps: 4000}
