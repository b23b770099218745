# Base of the ~2000-disk sheared layer family (consolidate.yaml, shear_basic.yaml).
# Morgan-like scales: a layer ~10 mm thick, σn = 40 MPa, quartz density with
# mass scaling so that shear at 0.1 µm/s is quasi-static (I ~ 1e-3), and a
# stiffness number κ = kn/(σn t) = 2000. Scenes including it change what
# differs with `set:` (key paths as in --set).
gouge: 1
plugins: [integrator, collider, cundall_strack, walls, packing, layer_measurements, basic_measurements, csv_writer]
domain:
  period_x: 8 mm
time:
  dt_safety: 0.5            # dt = 0.5 x the critical timestep (YADE convention, sqrt(m/K))
particles:
  - type: text_file
    file: ../packings/layer_2000.txt   # written by scenes/consolidate.yaml
    blocked_groups: {bottom_wall: xyZ, top_wall: xyZ}
    density: 2650 kg/m^3
    density_scale: 3.6e15
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 8e10 N/m            # κ = kn / (σn t) = 8e10 / (4e7 · 1) = 2000
    ks_ratio: 1
    friction: 0.3
  - type: wall_controller
    label: wall
    normal_stress: 40 MPa
    max_normal_velocity: 1 um/s
    servo_gain: 1
    thickness: 1 m
    program:
      - {velocity: 0.1 um/s, strain: 1.0}
  - type: newton
    damping: 0.02           # low: local damping drags on grains moving with the wall (µf bias)
    rolling: 0              # Morgan's 0 % rolling: rotations fixed
    rolling_group: gouge
output:
  every: 500
  flush_interval: 10 s
  progress: friction
  measure:
    - type: shear_layer          # friction, friction_bottom, stresses, thickness, volume_strain, shear_strain, porosity
    - type: contact_stats        # coordination, sliding_fraction, contacts
    - type: spin_energy          # mean_spin, kinetic_energy, inertial_number
    - type: velocity_profile     # vprofile_00..09, localization
    - type: energy_balance       # work_in, elastic_energy, dissipation, energy_residual(_relative)
    - type: quantity
      names: [wall.displacement, wall.normal_velocity, wall.segment]
