#!/usr/bin/env bash
# The held-out crossings the event and seed figures plan: DIR/crossing/n<N>-o<O> holds 5 antipodal
# swaps of N = 4, 8, 16 UAVs, without (O = 0) and with (O = 1) a central sphere, seed 11.
#   bash scripts/crossing-cases.sh BIN DIR
set -euo pipefail
bin=$1 dir=$2
for n in 4 8 16; do
  for o in 0 1; do
    "$bin" generate --preset crossing --uavs $n --obstacles $o --count 5 --seed 11 \
      --out "$dir/crossing/n$n-o$o" >/dev/null
  done
done
