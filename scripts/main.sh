#!/usr/bin/env bash
# Installs what is missing, builds tau4d and runs the main job into out/paper.
# Until `tau4d paper` exists (issue 4), the main job is a demo of the paper's setting: generate
# the 100 cases of seed 1 and plan the 95 test cases with fixed-k I-tau-G.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTAU4D_BUILD_TESTS=OFF -DTAU4D_BUILD_BENCH=OFF >/dev/null
cmake --build build -j"$jobs" --target tau4d

out=out/paper
if build/tau4d paper --help >/dev/null 2>&1; then
  exec build/tau4d paper --out "$out" "$@"
fi
build/tau4d generate --count 100 --seed 1 --out "$out/cases"
mkdir -p "$out/plans"
for i in $(seq -f "%03g" 5 99); do
  build/tau4d plan --scenario "$out/cases/case-$i.json" --planner itaug --k 0.3,0.3,0.3 \
    --out "$out/plans/case-$i.itaug.json"
done
echo "plans in $out/plans"
