# Layer size study (issue P7), step 2: shear each packing of
# size_consolidate.yaml (and the committed 2000-disk one) to 30 % strain
# with the production settings of scenes/shear_basic.yaml. Packing paths are
# relative to the working directory: run from the repository root.
sweep: 1
scene: ../../scenes/shear_basic.yaml
output_dir: out/accuracy_size/shear
threads: 1
set:
  - "engines.wall.program=[{velocity: 0.1 um/s, strain: 0.3}]"
  - output.writers=[]
  - output.snapshot_every=0
  - output.every=200
cases:
  - {name: N500_s1, set: {domain.period_x: 2 mm, particles.0.file: out/accuracy_size/consolidate/N500_s1.packing.txt}}
  - {name: N500_s2, set: {domain.period_x: 2 mm, particles.0.file: out/accuracy_size/consolidate/N500_s2.packing.txt}}
  - {name: N1000_s1, set: {domain.period_x: 4 mm, particles.0.file: out/accuracy_size/consolidate/N1000_s1.packing.txt}}
  - {name: N1000_s2, set: {domain.period_x: 4 mm, particles.0.file: out/accuracy_size/consolidate/N1000_s2.packing.txt}}
  - {name: N2000_s1}
  - {name: N2000_s2, set: {particles.0.file: out/accuracy_size/consolidate/N2000_s2.packing.txt}}
  - {name: N4000_s1, set: {domain.period_x: 16 mm, particles.0.file: out/accuracy_size/consolidate/N4000_s1.packing.txt}}
  - {name: N8000_s1, set: {domain.period_x: 32 mm, particles.0.file: out/accuracy_size/consolidate/N8000_s1.packing.txt}}
