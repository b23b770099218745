# Figures 2-4 of Morgan (2002), first stage: constant-velocity shear of the
# three packings at 0.1, 0.01 and 0.001 um/s to 138 % strain, with contact
# healing (b 0.01) and without (b 0, the control), at a fixed inertial
# number: the density scale goes as 1/V^2 (3.6e15, 3.6e17, 3.6e19), so
# I ~ 1e-3 at every velocity (docs/accuracy.md) and the steps per unit
# strain are the same. Without healing the three velocities are then one
# run rescaled in time: any rate dependence of the controls is noise, and
# with healing it is the contact ages alone (docs/reproduction.md).
#
# The last three cases slide with a stronger healing law (b 0.03) at
# 0.1 um/s only: the start of the second family of holds.
#
# Every case here counts the age from the contact's last slip (reset:
# sliding, set explicitly); the paper's rule, the age since the contact
# formed (the Morgan scene's own), is variant_reset_never_slide.yaml. The
# b 0 controls serve both: at b = 0 the rule changes only the age column.
#
# The second stage branches from each case's end state (138 %): the
# continuation to 150 % (fig3_continue.yaml), the holds (fig5_holds.yaml)
# and the velocity steps (fig7_steps_*.yaml). About 300 s per case on one
# core, 21 cases, ~55 min on two; resumable:
#
#   build/bin/gouge sweep validation/morgan2002/fig3_slide.yaml -j 2
sweep: 1
scene: ../../scenes/morgan2002/shear.yaml
output_dir: out/morgan2002/slide
threads: 1
cases:
  - {name: seed1_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed1_v0.1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed1_v0.01_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e17, engines.contact_healing.b: 0.01, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.01 um/s, strain: 1.38}]}}
  - {name: seed1_v0.01_b0, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e17, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.01 um/s, strain: 1.38}]}}
  - {name: seed1_v0.001_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e19, engines.contact_healing.b: 0.01, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.001 um/s, strain: 1.38}]}}
  - {name: seed1_v0.001_b0, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e19, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.001 um/s, strain: 1.38}]}}
  - {name: seed2_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed2_v0.1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed2_v0.01_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e17, engines.contact_healing.b: 0.01, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.01 um/s, strain: 1.38}]}}
  - {name: seed2_v0.01_b0, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e17, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.01 um/s, strain: 1.38}]}}
  - {name: seed2_v0.001_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e19, engines.contact_healing.b: 0.01, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.001 um/s, strain: 1.38}]}}
  - {name: seed2_v0.001_b0, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e19, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.001 um/s, strain: 1.38}]}}
  - {name: seed3_v0.1_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.01, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed3_v0.1_b0, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed3_v0.01_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e17, engines.contact_healing.b: 0.01, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.01 um/s, strain: 1.38}]}}
  - {name: seed3_v0.01_b0, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e17, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.01 um/s, strain: 1.38}]}}
  - {name: seed3_v0.001_b0.01, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e19, engines.contact_healing.b: 0.01, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.001 um/s, strain: 1.38}]}}
  - {name: seed3_v0.001_b0, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e19, engines.contact_healing.b: 0, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.001 um/s, strain: 1.38}]}}
  - {name: seed1_v0.1_b0.03, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.03, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed2_v0.1_b0.03, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.03, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
  - {name: seed3_v0.1_b0.03, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, particles.0.density_scale: 3.6e15, engines.contact_healing.b: 0.03, engines.contact_healing.reset: sliding, engines.wall.program: [{velocity: 0.1 um/s, strain: 1.38}]}}
