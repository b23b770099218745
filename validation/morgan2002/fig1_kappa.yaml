# Figure 1's end members at a stiffer contact: mu_p 0.3, rolling free and
# none, kappa = kn/(sigma_n t) = 1e5 (kn 4e12 N/m) instead of the layer's
# 1e4, three packings, 40 % strain at 0.1 um/s as fig1.yaml. The accuracy
# study (docs/accuracy.md section 3) put mean mu_f at kappa 1e4 about 0.05
# below kappa 1e5 on one packing over 30 % strain; this checks the two
# numbers the paper states. The packings were consolidated at kappa 1e4:
# their overlaps relax in the first per cent of strain, before the window
# (15-40 %). About 3x the steps of a fig1 case (dt ~ 1/sqrt(kn)).
#
#   build/bin/gouge sweep validation/morgan2002/fig1_kappa.yaml -j 2
#   /usr/bin/python3 validation/morgan2002/analyze_fig1.py out/morgan2002/fig1_kappa \
#       --summary validation/morgan2002/fig1_kappa/summary.json
sweep: 1
scene: ../../scenes/morgan2002/base.yaml
output_dir: out/morgan2002/fig1_kappa
threads: 1
set: [output.snapshot_every=0, output.every=1000, engines.cundall_strack.kn=4e12 N/m]
grid:
  particles.0.file: [scenes/morgan2002/packings/seed1.txt, scenes/morgan2002/packings/seed2.txt,
                     scenes/morgan2002/packings/seed3.txt]
  engines.cundall_strack.friction: [0.3]
  engines.newton.rolling: [1, 0]
