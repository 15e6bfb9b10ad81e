#!/usr/bin/env bash
# The README's mix-trained model: the campaign's mix (case seed 7, first 300 cases, 5 episodes
# each) with configs/train-mixed.json, trained with SEED (1 unless given) into OUT.
#   bash scripts/mix-model.sh BIN OUT [SEED]
set -euo pipefail
bin=$1 out=$2 seed=${3:-1}
root="$(cd "$(dirname "$0")/.." && pwd)"
"$bin" train --preset mixed --case-seed 7 --first 300 --episodes 5 --seed "$seed" --quiet \
  --config "$root/configs/train-mixed.json" --out "$out"
