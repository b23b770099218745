# Layer size study (issue P7), step 1: consolidate layers of ~500 to ~8000
# disks (period_x 2 to 16 mm, the same ~10 mm thickness and grain sizes as
# scenes/consolidate.yaml), two seeds at the small sizes and a second
# 2000-disk packing. Step 2 is size_shear.yaml. Run from the repository root:
#
#   build/bin/gouge sweep validation/accuracy/size_consolidate.yaml -j 2
#   build/bin/gouge sweep validation/accuracy/size_shear.yaml -j 2
#   /usr/bin/python3 validation/accuracy/analyze_size.py
sweep: 1
scene: ../../scenes/consolidate.yaml
output_dir: out/accuracy_size/consolidate
threads: 1
set: [output.snapshot_every=0]
cases:
  - {name: N500_s1, set: {domain.period_x: 2 mm, particles.0.count: 500, particles.0.seed: 11}}
  - {name: N500_s2, set: {domain.period_x: 2 mm, particles.0.count: 500, particles.0.seed: 12}}
  - {name: N1000_s1, set: {domain.period_x: 4 mm, particles.0.count: 1000, particles.0.seed: 21}}
  - {name: N1000_s2, set: {domain.period_x: 4 mm, particles.0.count: 1000, particles.0.seed: 22}}
  - {name: N2000_s2, set: {particles.0.seed: 2027}}
  - {name: N4000_s1, set: {domain.period_x: 16 mm, particles.0.count: 4000, particles.0.seed: 41}}
  - {name: N8000_s1, set: {domain.period_x: 32 mm, particles.0.count: 8000, particles.0.seed: 81}}
