# A disk on an anchor spring: T = 2π sqrt(m/k).
# m = ρπr²t = 1000 kg/m^3 · π · (0.1 m)² · 1 m = 31.4159 kg, k = 1000 N/m → T = 1.1137 s.
title: disk on an anchor spring (out-of-tree plugin example)
plugins: [integrator, anchor_spring, basic_measurements]
time: {dt: 0.1 ms}
particles:
  - type: inline
    density: 1000 kg/m^3
    xyr: [[0 m, 0 m, 0.1 m]]
    velocity: [0.1 m/s, 0 m/s]
engines:
  - type: force_resetter
  - type: anchor_spring
    stiffness: 1000 N/m
  - type: newton
run: {time: 5 s}
output:
  file: anchor_spring.h5
  every: 10
  measure:
    - {type: probe, particle: 0}
