# The healing-clock factor (issue P7): is a layer sheared at 0.1 um/s with
# the healing clock running f times faster the same as the layer sheared
# f times slower at the same inertial number? At a fixed inertial number a
# run at V/f with the density scaled by f^2 is the V run slowed down f times
# in time (local damping, the servo and the contact law do not depend on the
# time scale), so only the contact ages can tell the two apart, and the
# clock factor gives them the ages of the slow run. The references are the
# fixed-inertia slides of validation/morgan2002/fig3_slide.yaml at 0.01 and
# 0.001 um/s (density 3.6e17, 3.6e19); the comparison is over 30-60 %
# strain, three packings (clock_factor.py). About 130 s per case.
#
#   build/bin/gouge sweep validation/accuracy/clock_factor.yaml -j 2
#   /usr/bin/python3 validation/accuracy/clock_factor.py
sweep: 1
scene: ../../scenes/morgan2002/shear.yaml
output_dir: out/accuracy_clock
threads: 1
set: [output.snapshot_every=0, "engines.wall.program=[{velocity: 0.1 um/s, strain: 0.6}]", engines.contact_healing.b=0.01,
      engines.contact_healing.reset=sliding]
grid:
  particles.0.file: [scenes/morgan2002/packings/seed1.txt, scenes/morgan2002/packings/seed2.txt,
                     scenes/morgan2002/packings/seed3.txt]
  engines.contact_healing.clock_factor: [10, 100]
