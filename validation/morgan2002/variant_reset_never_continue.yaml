# Variant reset: never - the continuations of fig3_continue.yaml from variant_reset_never_slide.yaml
#
# strain at the same velocity, density and healing law (an unchanged branch continues the run
# bit for bit); the 0.1 um/s slides to 158 %, the control of the velocity steps (Figure 7).
# The analysis joins the two parts. ~30-45 s per case.
#
#   build/bin/gouge sweep validation/morgan2002/variant_reset_never_continue.yaml -j 2
sweep: 1
scene: ../../scenes/morgan2002/shear.yaml
output_dir: out/morgan2002/reset_never/continue
threads: 1
cases:
  - {name: seed1_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.2}]}, args: [--from, out/morgan2002/reset_never/slide/seed1_v0.1_b0.01.ckpt.h5]}
  - {name: seed1_v0.01_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e17, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.01 um/s, strain: 0.12}]}, args: [--from, out/morgan2002/reset_never/slide/seed1_v0.01_b0.01.ckpt.h5]}
  - {name: seed1_v0.001_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e19, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.001 um/s, strain: 0.12}]}, args: [--from, out/morgan2002/reset_never/slide/seed1_v0.001_b0.01.ckpt.h5]}
  - {name: seed1_v0.1_b0.03, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.03, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.2}]}, args: [--from, out/morgan2002/reset_never/slide/seed1_v0.1_b0.03.ckpt.h5]}
  - {name: seed2_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.2}]}, args: [--from, out/morgan2002/reset_never/slide/seed2_v0.1_b0.01.ckpt.h5]}
  - {name: seed2_v0.01_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e17, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.01 um/s, strain: 0.12}]}, args: [--from, out/morgan2002/reset_never/slide/seed2_v0.01_b0.01.ckpt.h5]}
  - {name: seed2_v0.001_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e19, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.001 um/s, strain: 0.12}]}, args: [--from, out/morgan2002/reset_never/slide/seed2_v0.001_b0.01.ckpt.h5]}
  - {name: seed2_v0.1_b0.03, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.03, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.2}]}, args: [--from, out/morgan2002/reset_never/slide/seed2_v0.1_b0.03.ckpt.h5]}
  - {name: seed3_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.2}]}, args: [--from, out/morgan2002/reset_never/slide/seed3_v0.1_b0.01.ckpt.h5]}
  - {name: seed3_v0.01_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e17, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.01 um/s, strain: 0.12}]}, args: [--from, out/morgan2002/reset_never/slide/seed3_v0.01_b0.01.ckpt.h5]}
  - {name: seed3_v0.001_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e19, engines.contact_healing.b: 0.01, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.001 um/s, strain: 0.12}]}, args: [--from, out/morgan2002/reset_never/slide/seed3_v0.001_b0.01.ckpt.h5]}
  - {name: seed3_v0.1_b0.03, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.03, engines.contact_healing.reset: never, engines.wall.program: [{velocity: 0.1 um/s, strain: 0.2}]}, args: [--from, out/morgan2002/reset_never/slide/seed3_v0.1_b0.03.ckpt.h5]}
