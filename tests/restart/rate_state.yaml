# The restart matrix's rate-and-state layer: the 2000-disk layer of
# scenes/base/layer_2000.yaml with Dieterich-Ruina friction (aging law) at
# every contact instead of cundall_strack.
include: ../../scenes/base/layer_2000.yaml
plugins: [integrator, collider, rate_state, walls, packing, layer_measurements, basic_measurements]
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: rate_state_contacts
    kn: 8e10 N/m
    mu0: 0.3
    a: 0.01
    b: 0.015
    v0: 0.1 um/s
    dc: 1 nm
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
