title: "parity: the cluster with rotations blocked (rolling 0) and local damping 0.02"
include: cluster.yaml
set:
  engines.newton.damping: 0.02
  engines.newton.rolling: 0
