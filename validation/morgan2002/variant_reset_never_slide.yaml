# Variant: the healing age counts from when the contact formed (contact_healing.reset: never)
#
# Slides of packings 1-3 at 0.1, 0.01 and 0.001 um/s (fixed inertia) to 138 % with b 0.01, and at
# 0.1 um/s with b 0.03. Packing 1's b 0.01 slides ran first (session 5).
# Written by make_branch_sweeps.py; the holds from them: variant_reset_never_holds.yaml.
#
#   build/bin/gouge sweep validation/morgan2002/variant_reset_never_slide.yaml -j 2
sweep: 1
scene: ../../scenes/morgan2002/shear.yaml
output_dir: out/morgan2002/reset_never/slide
threads: 1
cases:
  - {name: seed1_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed1_v0.01_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e17, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.01 um/s, strain: 1.38}]}}
  - {name: seed1_v0.001_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e19, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.001 um/s, strain: 1.38}]}}
  - {name: seed2_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed3_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed1_v0.1_b0.03, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.03, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed2_v0.1_b0.03, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.03, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed3_v0.1_b0.03, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.03, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed2_v0.01_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e17, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.01 um/s, strain: 1.38}]}}
  - {name: seed2_v0.001_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e19, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.001 um/s, strain: 1.38}]}}
  - {name: seed3_v0.01_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e17, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.01 um/s, strain: 1.38}]}}
  - {name: seed3_v0.001_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e19, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.001 um/s, strain: 1.38}]}}
