# Figure 7, steps up (x100) from the ends of fig7_down.yaml
#
# 0.1 strain (fixed density: 0.06) after the step, back at 0.1 um/s (or at
# the clock of 0.1 um/s).
# Written by make_branch_sweeps.py.
#
#   build/bin/gouge sweep validation/morgan2002/fig7_up.yaml -j 2
sweep: 1
scene: ../../scenes/morgan2002/shear.yaml
output_dir: out/morgan2002/steps_up
threads: 1
cases:
  - {name: fixed_inertia_seed1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.clock_factor: 1, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.1}]}, args: [--from, out/morgan2002/steps_down/fixed_inertia_seed1_b0.01.ckpt.h5]}
  - {name: fixed_inertia_seed1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.clock_factor: 1, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.1}]}, args: [--from, out/morgan2002/steps_down/fixed_inertia_seed1_b0.ckpt.h5]}
  - {name: fixed_inertia_seed2_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.clock_factor: 1, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.1}]}, args: [--from, out/morgan2002/steps_down/fixed_inertia_seed2_b0.01.ckpt.h5]}
  - {name: fixed_inertia_seed2_b0, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.clock_factor: 1, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.1}]}, args: [--from, out/morgan2002/steps_down/fixed_inertia_seed2_b0.ckpt.h5]}
  - {name: fixed_inertia_seed3_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.clock_factor: 1, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.1}]}, args: [--from, out/morgan2002/steps_down/fixed_inertia_seed3_b0.01.ckpt.h5]}
  - {name: fixed_inertia_seed3_b0, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.clock_factor: 1, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.1}]}, args: [--from, out/morgan2002/steps_down/fixed_inertia_seed3_b0.ckpt.h5]}
  - {name: fixed_density_seed1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.06}]}, args: [--from, out/morgan2002/steps_down/fixed_density_seed1_b0.01.ckpt.h5]}
  - {name: fixed_density_seed2_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.06}]}, args: [--from, out/morgan2002/steps_down/fixed_density_seed2_b0.01.ckpt.h5]}
  - {name: fixed_density_seed3_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.06}]}, args: [--from, out/morgan2002/steps_down/fixed_density_seed3_b0.01.ckpt.h5]}
  - {name: fixed_density_seed1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.06}]}, args: [--from, out/morgan2002/steps_down/fixed_density_seed1_b0.ckpt.h5]}
  - {name: fixed_density_seed2_b0, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.06}]}, args: [--from, out/morgan2002/steps_down/fixed_density_seed2_b0.ckpt.h5]}
  - {name: fixed_density_seed3_b0, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.06}]}, args: [--from, out/morgan2002/steps_down/fixed_density_seed3_b0.ckpt.h5]}
