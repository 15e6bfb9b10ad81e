#!/usr/bin/env bash
# Puts the contents of BLOCK between the README's lines BEGIN and END (both kept), replacing what
# was there: the figure scripts' one way of writing their README blocks.
#   bash scripts/readme-block.sh BEGIN END BLOCK
set -euo pipefail
cd "$(dirname "$0")/.."
begin=$1 end=$2 block=$3
grep -qxF "$begin" README.md || { echo "readme-block: README.md has no line '$begin'" >&2; exit 1; }
grep -qxF "$end" README.md || { echo "readme-block: README.md has no line '$end'" >&2; exit 1; }
awk -v b="$begin" -v e="$end" -v f="$block" '
  $0 == b {print; while ((getline line < f) > 0) print line; skip = 1; next}
  $0 == e {skip = 0}
  !skip {print}' README.md > README.md.new
mv README.md.new README.md
