# The restart matrix's static/dynamic-friction layer: the 2000-disk layer of
# scenes/base/layer_2000.yaml with µs 0.5 / µd 0.3 at every contact, and the
# stiffness from a Young's modulus (kn = 2 E r1 r2/(r1 + r2), about the base's
# 8e10 N/m) with a viscous normal dashpot: the law's `young` and damped paths.
include: ../../scenes/base/layer_2000.yaml
plugins: [integrator, collider, cundall_strack, contact_memory, walls, packing, layer_measurements, basic_measurements]
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    young: 6.4e14 Pa
    restitution: 0.5
    friction: 0.3
  - type: static_dynamic_friction
    mu_static: 0.5
    mu_dynamic: 0.3
  - type: wall_controller
    label: wall
    normal_stress: 40 MPa
    max_normal_velocity: 1 um/s
    thickness: 1 m
    program:
      - {velocity: 0.1 um/s, strain: 1.0}
  - type: newton
    damping: 0.02
    rolling: 0
    rolling_group: gouge
