title: "parity: the cluster with size-dependent stiffness (young), YADE's own"
include: base.yaml
particles:
  - {type: inline, group: floor, density: 1000 kg/m^3, unit: mm, blocked_dofs: xyZ,
     xyr: [[0.5, -0.6, 0.5], [1.5, -0.6, 0.5], [2.5, -0.6, 0.5], [3.5, -0.6, 0.5], [4.5, -0.6, 0.5],
           [5.5, -0.6, 0.5], [6.5, -0.6, 0.5], [7.5, -0.6, 0.5]]}
  - type: random_disks
    count: 20
    x_range: [0 mm, 8 mm]
    y_range: [0 mm, 16 mm]
    r_min: 0.6 mm
    r_max: 1.0 mm
    seed: 3
    density: 1000 kg/m^3
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    young: 3e8 Pa   # kn = 2 E r1 r2/(r1 + r2): about 1.6e5 to 3e5 N/m here
    ks_ratio: 0.25
    friction: 0.5
    yade_friction_angle: true
  - type: body_force
    acceleration: [0 m/s^2, -200 m/s^2]
  - type: newton
    damping: 0
plugins: [integrator, collider, cundall_strack, body_force, packing]
run: {steps: 10000}
