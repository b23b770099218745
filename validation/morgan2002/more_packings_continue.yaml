# Packings 4-9 - the 0.1 um/s slides of more_packings_slide.yaml continued from 138 % to 158 %
#
# at the same velocity and healing law: the constant-velocity control of the velocity steps.
# ~20 s per case. Written by make_branch_sweeps.py.
#
#   build/bin/gouge sweep validation/morgan2002/more_packings_continue.yaml -j 2
sweep: 1
scene: ../../scenes/morgan2002/shear.yaml
output_dir: out/morgan2002/more_packings/continue
threads: 1
cases:
  - {name: seed4_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed4.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.2}]}, args: [--from, out/morgan2002/more_packings/slide/seed4_v0.1_b0.01.ckpt.h5]}
  - {name: seed4_v0.1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed4.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.2}]}, args: [--from, out/morgan2002/more_packings/slide/seed4_v0.1_b0.ckpt.h5]}
  - {name: seed5_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed5.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.2}]}, args: [--from, out/morgan2002/more_packings/slide/seed5_v0.1_b0.01.ckpt.h5]}
  - {name: seed5_v0.1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed5.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.2}]}, args: [--from, out/morgan2002/more_packings/slide/seed5_v0.1_b0.ckpt.h5]}
  - {name: seed6_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed6.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.2}]}, args: [--from, out/morgan2002/more_packings/slide/seed6_v0.1_b0.01.ckpt.h5]}
  - {name: seed6_v0.1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed6.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.2}]}, args: [--from, out/morgan2002/more_packings/slide/seed6_v0.1_b0.ckpt.h5]}
  - {name: seed7_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed7.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.2}]}, args: [--from, out/morgan2002/more_packings/slide/seed7_v0.1_b0.01.ckpt.h5]}
  - {name: seed7_v0.1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed7.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.2}]}, args: [--from, out/morgan2002/more_packings/slide/seed7_v0.1_b0.ckpt.h5]}
  - {name: seed8_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed8.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.2}]}, args: [--from, out/morgan2002/more_packings/slide/seed8_v0.1_b0.01.ckpt.h5]}
  - {name: seed8_v0.1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed8.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.2}]}, args: [--from, out/morgan2002/more_packings/slide/seed8_v0.1_b0.ckpt.h5]}
  - {name: seed9_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed9.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.2}]}, args: [--from, out/morgan2002/more_packings/slide/seed9_v0.1_b0.01.ckpt.h5]}
  - {name: seed9_v0.1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed9.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.2}]}, args: [--from, out/morgan2002/more_packings/slide/seed9_v0.1_b0.ckpt.h5]}
