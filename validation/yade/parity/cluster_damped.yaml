title: "parity: the cluster with Cundall local damping 0.02 on translations and rotations"
include: cluster.yaml
set:
  engines.newton.damping: 0.02
