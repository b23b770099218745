# Base of the Morgan (2002) reproduction family (issue P4): a layer between
# rough walls ~9 mm apart, periodic along x over 10 mm (>= the gap), ~2250
# polydisperse disks (radii uniform in 0.075-0.125 mm), sigma_n = 40 MPa.
# Settings from docs/accuracy.md §5 (mean mu_f at constant velocity):
#   dt = 0.5 dt_crit; density scale 3.6e15, so I ~ 1e-3 at 0.1 um/s;
#   kappa = kn / (sigma_n t) = 1e4 (kn = 4e11 N/m): mu_f 0.025 from kappa 1e5,
#   where the earlier kappa = 2e3 was 0.07 below it;
#   local damping 0.02.
# The packing is one of packings/seed{1,2,3}.txt, written by consolidate.yaml.
gouge: 1
plugins: [integrator, collider, cundall_strack, walls, packing, layer_measurements, basic_measurements]
domain:
  period_x: 10 mm
time:
  dt_safety: 0.5
particles:
  - type: text_file
    file: packings/seed1.txt
    blocked_groups: {bottom_wall: xyZ, top_wall: xyZ}
    density: 2650 kg/m^3
    density_scale: 3.6e15
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 4e11 N/m            # kappa = 1e4
    ks_ratio: 1
    friction: 0.3
  - type: wall_controller
    label: wall
    normal_stress: 40 MPa
    max_normal_velocity: 1 um/s
    thickness: 1 m
    program:
      - {velocity: 0.1 um/s, strain: 0.4}
  - type: newton
    damping: 0.02
    rolling: 0              # Morgan's 0 % rolling: rotations fixed
    rolling_group: gouge
output:
  every: 500
  flush_interval: 10 s
  progress: friction
  measure:
    - type: shear_layer          # friction (top wall), friction_bottom, stresses, thickness, volume_strain, shear_strain
    - type: contact_stats        # coordination, sliding_fraction, contacts
    - type: spin_energy          # mean_spin, kinetic_energy, inertial_number
    - type: velocity_profile     # vprofile_00..09, localization
    - type: energy_balance       # work_in, elastic_energy, dissipation, energy_residual(_relative)
    - type: quantity
      names: [wall.displacement, wall.normal_velocity, wall.segment, newton.damping_dissipation]
