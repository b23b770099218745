# The ~2000-disk sheared layer of scenes/shear_basic.yaml (40 MPa, µp 0.3,
# no rolling) with the Hertz-Mindlin law of this directory instead of
# cundall_strack, to 3 % strain. kn_h is chosen so that the tangent stiffness
# 1.5 kn_h δ^0.5 at the layer's typical overlap (δ ~ 1e-7 m, fn ~ 8 kN) is
# the built-in scene's 8e10 N/m.
#
#   GOUGE_PLUGIN_PATH=build gouge run scene.yaml
gouge: 1
title: Hertz-Mindlin sheared layer (out-of-tree law), 3 % strain
plugins: [integrator, collider, hertz_mindlin, walls, packing, layer_measurements, basic_measurements]
domain:
  period_x: 8 mm
time:
  dt_safety: 0.5
particles:
  - type: text_file
    file: ../../../scenes/packings/layer_2000.txt
    blocked_groups: {bottom_wall: xyZ, top_wall: xyZ}
    density: 2650 kg/m^3
    density_scale: 3.6e15
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: hertz_mindlin
    kn_h: 1.7e14 N/m^1.5
    ks: 8e10 N/m
    friction: 0.3
  - type: wall_controller
    label: wall
    normal_stress: 40 MPa
    max_normal_velocity: 1 um/s
    servo_gain: 1
    thickness: 1 m
    program:
      - {velocity: 0.1 um/s, strain: 0.03}
  - type: newton
    damping: 0.02
    rolling: 0
    rolling_group: gouge
output:
  file: hertz_mindlin.h5
  every: 200
  snapshot_every: 0
  measure:
    - type: shear_layer
    - type: contact_stats
    - type: energy_balance
