#!/usr/bin/env bash
# The paper's cases and the model trained on them as `tau4d paper` does: DIR/paper holds the 100
# cases of seed 1, DIR/model.json the tau-MAQL model trained on the first 5 (200 episodes).
# The figure scripts that compare against the paper-trained policy start from here.
#   bash scripts/paper-model.sh BIN DIR
set -euo pipefail
bin=$1 dir=$2
"$bin" generate --count 100 --seed 1 --out "$dir/paper" >/dev/null
"$bin" train --cases "$dir/paper" --first 5 --episodes 200 --seed 1 --quiet --out "$dir/model.json"
