# Error against run time of the sheared 2000-disk layer (issue P7): one
# setting varied at a time around the production settings of
# scenes/shear_basic.yaml (dt_safety 0.5, density_scale 3.6e15 so I ~ 1e-3,
# kappa 2000, local damping 0.02), sheared to 30 % strain at 0.1 um/s.
# Two round-off realizations of the baseline (dt_safety x (1 +- 1e-9)) give
# the chaotic scatter a systematic error must exceed; every other point has
# two of its own (<case>_r1, <case>_r2, added in session 6 with the point
# I ~ 1e-5, I_3.6e11), so each point carries its own scatter; the I ~ 1e-5
# reference gained its own in session 7 (I_3.6e11_r1, _r2).
#
#   build/bin/gouge sweep validation/accuracy/layer_study.yaml -j 2   # ~35 min on 2 cores, resumable;
#                                                                     # the session-6 cases ~50 min more,
#                                                                     # the session-7 ones ~30 min more
#   /usr/bin/python3 validation/accuracy/analyze_layer.py out/accuracy_layer
sweep: 1
scene: ../../scenes/shear_basic.yaml
output_dir: out/accuracy_layer
threads: 1
set:
  - "engines.wall.program=[{velocity: 0.1 um/s, strain: 0.3}]"
  - output.writers=[]
  - output.snapshot_every=0
  - output.every=200
cases:
  - {name: base}
  - {name: base_r1, set: {time.dt_safety: 0.5000000005}}
  - {name: base_r2, set: {time.dt_safety: 0.4999999995}}
  - {name: dt0.1, set: {time.dt_safety: 0.1}}
  - {name: dt0.2, set: {time.dt_safety: 0.2}}
  - {name: dt0.8, set: {time.dt_safety: 0.8}}
  - {name: I_3.6e17, set: {particles.0.density_scale: 3.6e17}}
  - {name: I_3.6e16, set: {particles.0.density_scale: 3.6e16}}
  - {name: I_3.6e14, set: {particles.0.density_scale: 3.6e14}}
  - {name: I_3.6e13, set: {particles.0.density_scale: 3.6e13}}
  - {name: I_3.6e12, set: {particles.0.density_scale: 3.6e12}}
  - {name: kappa1e3, set: {engines.cundall_strack.kn: 4e10 N/m}}
  - {name: kappa1e4, set: {engines.cundall_strack.kn: 4e11 N/m}}
  - {name: kappa1e5, set: {engines.cundall_strack.kn: 4e12 N/m}}
  - {name: damping0, set: {engines.newton.damping: 0}}
  - {name: damping0.1, set: {engines.newton.damping: 0.1}}
  - {name: damping0.2, set: {engines.newton.damping: 0.2}}
  # Session 6: I ~ 1e-5 (first: the longest, ~40 min on one core), then two
  # round-off realizations (dt_safety x (1 +- 1e-9)) of every point, the costly ones first.
  - {name: I_3.6e11, set: {particles.0.density_scale: 3.6e11}}
  - {name: I_3.6e12_r1, set: {particles.0.density_scale: 3.6e12, time.dt_safety: 0.5000000005}}
  - {name: I_3.6e12_r2, set: {particles.0.density_scale: 3.6e12, time.dt_safety: 0.4999999995}}
  - {name: I_3.6e13_r1, set: {particles.0.density_scale: 3.6e13, time.dt_safety: 0.5000000005}}
  - {name: I_3.6e13_r2, set: {particles.0.density_scale: 3.6e13, time.dt_safety: 0.4999999995}}
  - {name: kappa1e5_r1, set: {engines.cundall_strack.kn: 4e12 N/m, time.dt_safety: 0.5000000005}}
  - {name: kappa1e5_r2, set: {engines.cundall_strack.kn: 4e12 N/m, time.dt_safety: 0.4999999995}}
  - {name: dt0.1_r1, set: {time.dt_safety: 0.1000000001}}
  - {name: dt0.1_r2, set: {time.dt_safety: 0.0999999999}}
  - {name: I_3.6e14_r1, set: {particles.0.density_scale: 3.6e14, time.dt_safety: 0.5000000005}}
  - {name: I_3.6e14_r2, set: {particles.0.density_scale: 3.6e14, time.dt_safety: 0.4999999995}}
  - {name: dt0.2_r1, set: {time.dt_safety: 0.2000000002}}
  - {name: dt0.2_r2, set: {time.dt_safety: 0.1999999998}}
  - {name: kappa1e4_r1, set: {engines.cundall_strack.kn: 4e11 N/m, time.dt_safety: 0.5000000005}}
  - {name: kappa1e4_r2, set: {engines.cundall_strack.kn: 4e11 N/m, time.dt_safety: 0.4999999995}}
  - {name: damping0.1_r1, set: {engines.newton.damping: 0.1, time.dt_safety: 0.5000000005}}
  - {name: damping0.1_r2, set: {engines.newton.damping: 0.1, time.dt_safety: 0.4999999995}}
  - {name: damping0.2_r1, set: {engines.newton.damping: 0.2, time.dt_safety: 0.5000000005}}
  - {name: damping0.2_r2, set: {engines.newton.damping: 0.2, time.dt_safety: 0.4999999995}}
  - {name: damping0_r1, set: {engines.newton.damping: 0, time.dt_safety: 0.5000000005}}
  - {name: damping0_r2, set: {engines.newton.damping: 0, time.dt_safety: 0.4999999995}}
  - {name: kappa1e3_r1, set: {engines.cundall_strack.kn: 4e10 N/m, time.dt_safety: 0.5000000005}}
  - {name: kappa1e3_r2, set: {engines.cundall_strack.kn: 4e10 N/m, time.dt_safety: 0.4999999995}}
  - {name: dt0.8_r1, set: {time.dt_safety: 0.8000000008}}
  - {name: dt0.8_r2, set: {time.dt_safety: 0.7999999992}}
  - {name: I_3.6e16_r1, set: {particles.0.density_scale: 3.6e16, time.dt_safety: 0.5000000005}}
  - {name: I_3.6e16_r2, set: {particles.0.density_scale: 3.6e16, time.dt_safety: 0.4999999995}}
  - {name: I_3.6e17_r1, set: {particles.0.density_scale: 3.6e17, time.dt_safety: 0.5000000005}}
  - {name: I_3.6e17_r2, set: {particles.0.density_scale: 3.6e17, time.dt_safety: 0.4999999995}}
  # Session 7: the round-off realizations of the I ~ 1e-5 reference (~30 min each on one core).
  - {name: I_3.6e11_r1, set: {particles.0.density_scale: 3.6e11, time.dt_safety: 0.5000000005}}
  - {name: I_3.6e11_r2, set: {particles.0.density_scale: 3.6e11, time.dt_safety: 0.4999999995}}
