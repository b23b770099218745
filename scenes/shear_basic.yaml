# The quick sheared layer: ~2000 disks from the consolidated packing, sheared
# to 100 % strain at 0.1 µm/s under 40 MPa, interparticle friction µp = 0.3,
# no rolling (Morgan's 0 %). The README's default run: a few minutes on 2 cores.
#
#   build/bin/gouge run scenes/shear_basic.yaml
#   build/bin/gouge run scenes/shear_basic.yaml --set engines.newton.rolling=1   # free rolling
title: 2000-disk layer sheared to 100 % at 0.1 um/s, 40 MPa, mu_p 0.3, no rolling
include: base/layer_2000.yaml
set:
  output.file: out/shear_basic.h5
  output.snapshot_every: 50000
  output.writers: [{type: csv_series}]
