# Variant: static/dynamic friction (the paper's option 1), slides to 138 %
#
# Packings 1-3 at 0.1 and 0.001 um/s (fixed inertia), mu_s 0.4 / mu_d 0.3. ~300 s per case.
# Written by make_branch_sweeps.py; the holds from them: variant_static_dynamic_holds.yaml.
#
#   build/bin/gouge sweep validation/morgan2002/variant_static_dynamic_slide.yaml -j 2
sweep: 1
scene: ../../scenes/morgan2002/shear_static_dynamic.yaml
output_dir: out/morgan2002/static_dynamic/slide
threads: 1
cases:
  - {name: seed1_v0.1, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e15, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed2_v0.1, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e15, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed3_v0.1, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e15, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed1_v0.001, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e19, engines.wall.program: [{velocity: 0.001 um/s, strain: 1.38}]}}
  - {name: seed2_v0.001, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e19, engines.wall.program: [{velocity: 0.001 um/s, strain: 1.38}]}}
  - {name: seed3_v0.001, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e19, engines.wall.program: [{velocity: 0.001 um/s, strain: 1.38}]}}
