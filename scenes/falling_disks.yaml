# Three disks falling under gravity with local damping: the smallest scene
# that exercises plugins, the engine list, measurements, HDF5 and CSV output.
title: three disks falling under gravity
plugins: [integrator, body_force, basic_measurements, csv_writer]
time:
  dt: 1 ms
particles:
  - type: inline
    group: gouge
    density: 2650 kg/m^3
    unit: mm
    xyr: [[0, 0, 1], [3, 0, 0.5], [6, 0, 2]]
engines:
  - type: force_resetter
  - type: body_force
    acceleration: [0 m/s^2, -9.81 m/s^2]
  - type: newton
    damping: 0.1
run:
  time: 2 s
output:
  file: out/falling_disks.h5
  every: 10
  progress: kinetic_energy
  measure:
    - type: kinetic_energy
    - type: quantity
      names: [body_force.work]
  writers:
    - type: csv_series
