#!/usr/bin/env bash
# Regenerates the golden evaluation of the regression test (tests/golden/eval-seed3.json): six
# paper cases of seed 3 planned by itaug and drho. Run it only when a change is meant to move
# the figures, and say so in the commit. Expects build/tau4d.
set -euo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
build/tau4d generate --count 6 --seed 3 --out "$tmp/cases" 2>/dev/null
build/tau4d evaluate --cases "$tmp/cases" --skip 0 --planners itaug,drho --threads 1 --quiet \
  --out tests/golden/eval-seed3.json >/dev/null
echo "golden: wrote tests/golden/eval-seed3.json"
