# Variant reset: never - Figure 7, the paired control of the steps up: the ends of variant_reset_never_steps_down.yaml continued
#
# 0.01 strain at the slow leg's own velocity (or clock); the step up minus this is the direct
# effect, free of the fluctuations both share. Fixed density ~2 min per case.
# Written by make_branch_sweeps.py.
#
#   build/bin/gouge sweep validation/morgan2002/variant_reset_never_steps_stay.yaml -j 2
sweep: 1
scene: ../../scenes/morgan2002/shear.yaml
output_dir: out/morgan2002/reset_never/steps_stay
threads: 1
cases:
  - {name: fixed_inertia_seed1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.clock_factor: 100, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.01}]}, args: [--from, out/morgan2002/reset_never/steps_down/fixed_inertia_seed1_b0.01.ckpt.h5]}
  - {name: fixed_inertia_seed2_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.clock_factor: 100, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.01}]}, args: [--from, out/morgan2002/reset_never/steps_down/fixed_inertia_seed2_b0.01.ckpt.h5]}
  - {name: fixed_inertia_seed3_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.clock_factor: 100, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.01}]}, args: [--from, out/morgan2002/reset_never/steps_down/fixed_inertia_seed3_b0.01.ckpt.h5]}
  - {name: fixed_density_seed1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.001 um/s, strain: 0.01}]}, args: [--from, out/morgan2002/reset_never/steps_down/fixed_density_seed1_b0.01.ckpt.h5]}
  - {name: fixed_density_seed2_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.001 um/s, strain: 0.01}]}, args: [--from, out/morgan2002/reset_never/steps_down/fixed_density_seed2_b0.01.ckpt.h5]}
  - {name: fixed_density_seed3_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.001 um/s, strain: 0.01}]}, args: [--from, out/morgan2002/reset_never/steps_down/fixed_density_seed3_b0.01.ckpt.h5]}
