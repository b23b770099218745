#!/usr/bin/env bash
# The whole YADE cross-check, one command (docs/validation-yade.md):
#   1. step-by-step parity on every scene of validation/yade/parity/, each
#      also against YADE with E one ulp higher (the round-off horizon of the
#      chaotic ones), and validation/yade/parity_table.md (~25 minutes);
#   2. sheared 2000-disk layers, µp 0.1 0.3 0.5 0.8, rotations fixed and
#      free, to 100 % strain (about 50 minutes on two cores);
#   3. µp 0.8 without rolling from four starting packings, in both codes
#      (run_ensemble.sh with its defaults; about 25 minutes more);
#   4. µp 0.3, rotations fixed and free, from five packings (issue P5b;
#      about 70 minutes more).
set -euo pipefail
cd "$(dirname "$0")/../.."
bash validation/yade/run_parity.sh
MU="0.3 0.5 0.1 0.8" STRAIN=1.0 OUT=out/validation/yade/layers_full TAG=full bash validation/yade/run_layers.sh
bash validation/yade/run_ensemble.sh
SEEDS="2026 2027 2028 2029 2030" MU=0.3 ROLL="0 1" TOL=0.015 TAG=mu03 OUT=out/validation/yade/ensemble_mu03 \
  bash validation/yade/run_ensemble.sh
