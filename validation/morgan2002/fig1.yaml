# Figure 1 of Morgan (2002): bulk friction mu_f against interparticle
# friction mu_p for rolling from free (100 %) to none (0 %), from three
# independently consolidated packings (scenes/morgan2002/packings), each
# sheared to 40 % strain at 0.1 um/s. Rolling is restricted by local damping
# of the rotations (newton.rolling_method: damping, 1 - rolling); the
# explicit cases repeat mu_p = 0.3 with the other method (scaling each
# rotation increment). Packings come first in the grid, so a sweep cut short
# has whole packings. Run from the repository root (packing paths are
# relative to it); about 80 s per case on one core, 2 h 20 min on two for
# all 117 cases, resumable:
#
#   build/bin/gouge sweep validation/morgan2002/fig1.yaml -j 2
#   /usr/bin/python3 validation/morgan2002/analyze_fig1.py
sweep: 1
scene: ../../scenes/morgan2002/base.yaml
output_dir: out/morgan2002/fig1
threads: 1
set: [output.snapshot_every=0, output.every=1000]
grid:
  particles.0.file: [scenes/morgan2002/packings/seed1.txt, scenes/morgan2002/packings/seed2.txt,
                     scenes/morgan2002/packings/seed3.txt]
  engines.cundall_strack.friction: [0, 0.1, 0.2, 0.3, 0.5, 0.8, 1.0]
  engines.newton.rolling: [1, 0.75, 0.5, 0.25, 0]
cases:
  - {name: scaling_seed1_r0.75, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, engines.newton.rolling: 0.75, engines.newton.rolling_method: scaling}}
  - {name: scaling_seed1_r0.5, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, engines.newton.rolling: 0.5, engines.newton.rolling_method: scaling}}
  - {name: scaling_seed1_r0.25, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, engines.newton.rolling: 0.25, engines.newton.rolling_method: scaling}}
  - {name: scaling_seed1_r0, set: {particles.0.file: scenes/morgan2002/packings/seed1.txt, engines.newton.rolling: 0, engines.newton.rolling_method: scaling}}
  - {name: scaling_seed2_r0.75, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, engines.newton.rolling: 0.75, engines.newton.rolling_method: scaling}}
  - {name: scaling_seed2_r0.5, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, engines.newton.rolling: 0.5, engines.newton.rolling_method: scaling}}
  - {name: scaling_seed2_r0.25, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, engines.newton.rolling: 0.25, engines.newton.rolling_method: scaling}}
  - {name: scaling_seed2_r0, set: {particles.0.file: scenes/morgan2002/packings/seed2.txt, engines.newton.rolling: 0, engines.newton.rolling_method: scaling}}
  - {name: scaling_seed3_r0.75, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, engines.newton.rolling: 0.75, engines.newton.rolling_method: scaling}}
  - {name: scaling_seed3_r0.5, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, engines.newton.rolling: 0.5, engines.newton.rolling_method: scaling}}
  - {name: scaling_seed3_r0.25, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, engines.newton.rolling: 0.25, engines.newton.rolling_method: scaling}}
  - {name: scaling_seed3_r0, set: {particles.0.file: scenes/morgan2002/packings/seed3.txt, engines.newton.rolling: 0, engines.newton.rolling_method: scaling}}
