# Base of the step-by-step parity scenes against YADE: constant kn (YADE gets
# young = kn/r per body), YADE's tan(atan µ), no viscous damping, one snapshot
# per step for the comparison.
plugins: [integrator, collider, cundall_strack, body_force]
time: {dt: 1 us}
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 1e5 N/m
    ks_ratio: 0.25
    friction: 0.5
    yade_friction_angle: true
  - type: newton
    damping: 0
run: {steps: 2000}
output: {every: 1, snapshot_every: 1, snapshot_contacts: true}
