# Figure 7, steps down (x1/100) from the 138 % states of the 0.1 um/s slides
#
# fixed_inertia: the healing clock x100 at 0.1 um/s (the same as 0.001 um/s at density x1e4),
# 0.1 strain; fixed_density: the wall at 0.001 um/s (100x the cost per strain:
# 0.06 strain, ~10 min per leg). Each with healing (b 0.01) and without (the b 0 slide).
# Written by make_branch_sweeps.py. fig7_up.yaml steps back up from these.
#
#   build/bin/gouge sweep validation/morgan2002/fig7_down.yaml -j 2
sweep: 1
scene: ../../scenes/morgan2002/shear.yaml
output_dir: out/morgan2002/steps_down
threads: 1
cases:
  - {name: fixed_inertia_seed1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.clock_factor: 100, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.1}]}, args: [--from, out/morgan2002/slide/seed1_v0.1_b0.01.ckpt.h5]}
  - {name: fixed_inertia_seed1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.clock_factor: 100, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.1}]}, args: [--from, out/morgan2002/slide/seed1_v0.1_b0.ckpt.h5]}
  - {name: fixed_inertia_seed2_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.clock_factor: 100, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.1}]}, args: [--from, out/morgan2002/slide/seed2_v0.1_b0.01.ckpt.h5]}
  - {name: fixed_inertia_seed2_b0, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.clock_factor: 100, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.1}]}, args: [--from, out/morgan2002/slide/seed2_v0.1_b0.ckpt.h5]}
  - {name: fixed_inertia_seed3_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.clock_factor: 100, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.1}]}, args: [--from, out/morgan2002/slide/seed3_v0.1_b0.01.ckpt.h5]}
  - {name: fixed_inertia_seed3_b0, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.clock_factor: 100, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.1}]}, args: [--from, out/morgan2002/slide/seed3_v0.1_b0.ckpt.h5]}
  - {name: fixed_density_seed1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.001 um/s, strain: 0.06}]}, args: [--from, out/morgan2002/slide/seed1_v0.1_b0.01.ckpt.h5]}
  - {name: fixed_density_seed2_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.001 um/s, strain: 0.06}]}, args: [--from, out/morgan2002/slide/seed2_v0.1_b0.01.ckpt.h5]}
  - {name: fixed_density_seed3_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.001 um/s, strain: 0.06}]}, args: [--from, out/morgan2002/slide/seed3_v0.1_b0.01.ckpt.h5]}
  - {name: fixed_density_seed1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.001 um/s, strain: 0.06}]}, args: [--from, out/morgan2002/slide/seed1_v0.1_b0.ckpt.h5]}
  - {name: fixed_density_seed2_b0, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.001 um/s, strain: 0.06}]}, args: [--from, out/morgan2002/slide/seed2_v0.1_b0.ckpt.h5]}
  - {name: fixed_density_seed3_b0, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.001 um/s, strain: 0.06}]}, args: [--from, out/morgan2002/slide/seed3_v0.1_b0.ckpt.h5]}
