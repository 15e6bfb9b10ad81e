#!/usr/bin/env bash
# Installs what is missing, builds tau4d and runs the main job: `tau4d paper` with its defaults
# (generate the paper's 100 cases, train tau-MAQL on 5, evaluate 95 against I-tau-GDRHO and a
# fixed-k reference, print Tables 1-2), writing everything into out/paper.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTAU4D_BUILD_TESTS=OFF -DTAU4D_BUILD_BENCH=OFF \
  -DTAU4D_PYTHON=ON -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null  # Debian's, with numpy
cmake --build build -j"$jobs"  # tau4d and the report's web bundle
exec build/tau4d paper --out out/paper "$@"
