# Slide-hold-slide: shear at 0.1 µm/s to 20 % strain, hold the wall still
# (shear velocity 0, normal stress still held) for `hold`, then reload at
# 0.1 µm/s. With healing, friction relaxes during the hold and peaks above
# the steady value on reloading, the more the longer the hold. Every hold
# time starts from the same state: runs are bit-reproducible up to the hold.
#
#   build/bin/gouge run scenes/slide_hold_slide.yaml --set engines.wall.program.1.duration=100s
#   bash validation/slide_hold_slide/run.sh      # holds of 10 to 10000 s, with and without healing
title: slide-hold-slide with contact healing
include: shear_healing.yaml
set:
  engines.wall.program:
    - {velocity: 0.1 um/s, strain: 0.2}   # slide
    - {velocity: 0 m/s, duration: 1000 s}  # hold
    - {velocity: 0.1 um/s, strain: 0.06}  # slide again
  output.file: out/slide_hold_slide.h5
  output.every: 20           # 5 s: even the 10 s holds have samples
