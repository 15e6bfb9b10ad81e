#!/usr/bin/env bash
# The README's paper figures come from this script, never by hand: it runs `tau4d paper` with
# its defaults and puts its tables.txt between the README's figure markers.
#   bash scripts/readme-figures.sh          # regenerate the README block
#   bash scripts/readme-figures.sh --check  # fail when the committed block differs from a fresh
#                                           # run in anything deterministic (all but wall-clock
#                                           # decision times and real-time factors)
# Expects build/tau4d (scripts/main.sh or scripts/test.sh build it).
set -euo pipefail
cd "$(dirname "$0")/.."
begin='<!-- figures:paper:begin (scripts/readme-figures.sh writes this block) -->'
end='<!-- figures:paper:end -->'
out=build/readme-figures
build/tau4d paper --out "$out" --quiet >/dev/null
fresh="$out/tables.txt"

# The README block without its markers and code fences.
committed() {
  awk -v b="$begin" -v e="$end" '$0 == e {on = 0} on && $0 != "```" {print} $0 == b {on = 1}' README.md
}
# Masks what a run measures with a clock: Table 1's decision-time columns, the decision-time
# line, the real-time factors.
deterministic() {
  sed -E -e '/ m$/!s/^((tau-MAQL|I-tau-GDRHO|itaug fixed k) \(tau4d\)) +([^ ]+ +){5}/\1 <times> /' \
         -e '/^Decision time:/d' -e 's/ +[0-9]+x$/ <real time>/'
}

if [ "${1:-}" = "--check" ]; then
  if ! diff <(committed | deterministic) <(deterministic < "$fresh"); then
    echo "readme-figures: the README's paper figures differ from a fresh run (lines above);" >&2
    echo "readme-figures: run bash scripts/readme-figures.sh and commit README.md" >&2
    exit 1
  fi
  echo "readme-figures: the README's paper figures match a fresh run"
  exit 0
fi

grep -qF "$begin" README.md || { echo "readme-figures: README.md has no figure markers" >&2; exit 1; }
awk -v b="$begin" -v e="$end" -v f="$fresh" '
  $0 == b {print; print "```"; while ((getline line < f) > 0) print line; print "```"; skip = 1; next}
  $0 == e {skip = 0}
  !skip {print}' README.md > README.md.new
mv README.md.new README.md
echo "readme-figures: README.md updated from $fresh"
