# Packings 4-9 for the hold test: slides to 138 % at 0.1 um/s, b 0 and reset: never b 0.03 and 0.01
#
# Consolidate first: for s in 4 5 6 7 8 9: gouge run scenes/morgan2002/consolidate.yaml --set
# particles.0.seed=$s -o out/morgan2002/consolidate_seed$s.h5, then copy its packing.txt to
# scenes/morgan2002/packings/seed$s.txt. ~300 s per case. Written by make_branch_sweeps.py.
#
#   build/bin/gouge sweep validation/morgan2002/more_packings_slide.yaml -j 2
sweep: 1
scene: ../../scenes/morgan2002/shear.yaml
output_dir: out/morgan2002/more_packings/slide
threads: 1
cases:
  - {name: seed4_v0.1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed4.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed4_v0.1_b0.03, set: {particles.0.file: scenes/morgan2002/packings/seed4.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.03, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed4_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed4.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed5_v0.1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed5.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed5_v0.1_b0.03, set: {particles.0.file: scenes/morgan2002/packings/seed5.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.03, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed5_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed5.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed6_v0.1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed6.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed6_v0.1_b0.03, set: {particles.0.file: scenes/morgan2002/packings/seed6.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.03, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed6_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed6.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed7_v0.1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed7.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed7_v0.1_b0.03, set: {particles.0.file: scenes/morgan2002/packings/seed7.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.03, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed7_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed7.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed8_v0.1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed8.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed8_v0.1_b0.03, set: {particles.0.file: scenes/morgan2002/packings/seed8.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.03, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed8_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed8.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed9_v0.1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed9.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed9_v0.1_b0.03, set: {particles.0.file: scenes/morgan2002/packings/seed9.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.03, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed9_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed9.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
