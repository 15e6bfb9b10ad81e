#!/usr/bin/env bash
# The README's campaign tables: `tau4d campaign --preset mixed --count 200 --seed 1 --planners
# itaug,maql,drho --repair` with the defaults a new user gets (maql: the built-in default model,
# event decisions), then the 10,000-case run `--planners maql,itaug --repair` (about 20 min on 2
# cores), their summary tables and wall times written between the README's campaign markers.
# Timings depend on the machine and its load. Expects a Release build in build/.
#   bash scripts/campaign-figures.sh            # regenerate the README block
#   COUNT=20 LARGE=0 bash scripts/campaign-figures.sh --print   # 20 cases, no large run
set -euo pipefail
cd "$(dirname "$0")/.."
begin='<!-- figures:campaign:begin (scripts/campaign-figures.sh writes this block) -->'
end='<!-- figures:campaign:end -->'
grep -qF "$begin" README.md || { echo "campaign-figures: README.md has no campaign markers" >&2; exit 1; }
count=${COUNT:-200}
large=${LARGE:-10000}
work=build/campaign-figures
rm -rf "$work" && mkdir -p "$work"
start=$(date +%s)
build/tau4d campaign --preset mixed --count "$count" --seed 1 --planners itaug,maql,drho --repair \
  --quiet --out "$work/results.jsonl" > "$work/summary.txt"
seconds=$(($(date +%s) - start))
cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
{
  echo "\`tau4d campaign --preset mixed --count $count --seed 1 --planners itaug,maql,drho --repair\`"
  echo "(maql: the built-in default model, event decisions), measured by \`scripts/campaign-figures.sh\`"
  echo "on $(nproc) cores ($cpu), $(date -u +%Y-%m-%d): $((seconds / 60)) min $((seconds % 60)) s of wall"
  echo "time for $((count * 3)) plans; plan times are wall-clock medians and 99th percentiles per plan, repair"
  echo "included."
  echo
  echo '```'
  cat "$work/summary.txt"
  echo '```'
} > "$work/block.md"
if [ "$large" -gt 0 ]; then
  start=$(date +%s)
  build/tau4d campaign --preset mixed --count "$large" --seed 1 --planners maql,itaug --repair \
    --quiet --out "$work/large.jsonl" > "$work/large.txt"
  seconds=$(($(date +%s) - start))
  {
    echo
    echo "\`tau4d campaign --preset mixed --count $large --seed 1 --planners maql,itaug --repair\`: $((seconds / 60))"
    echo "min $((seconds % 60)) s of wall time for $((large * 2)) plans on the same machine."
    echo
    echo '```'
    cat "$work/large.txt"
    echo '```'
  } >> "$work/block.md"
fi
if [ "${1:-}" = "--print" ]; then cat "$work/block.md"; exit 0; fi
bash scripts/readme-block.sh "$begin" "$end" "$work/block.md"
echo "campaign-figures: README.md updated"
