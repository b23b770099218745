# Error against run time of the sheared 2000-disk layer (issue P7): one
# setting varied at a time around the production settings of
# scenes/shear_basic.yaml (dt_safety 0.5, density_scale 3.6e15 so I ~ 1e-3,
# kappa 2000, local damping 0.02), sheared to 30 % strain at 0.1 um/s.
# Two round-off realizations of the baseline (dt_safety x (1 +- 1e-9)) give
# the chaotic scatter a systematic error must exceed.
#
#   build/bin/gouge sweep validation/accuracy/layer_study.yaml -j 2   # ~35 min on 2 cores, resumable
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
