#!/usr/bin/env bash
# The README's fleet-scale figures come from this script, never by hand. It runs the scale sweep
# (build/tau4d_scale_sweep: one full plan with its independent check on tiled paper cases at
# N = 10 ... 10,000, on a lattice rotation and on an assigned swarm at N = 100 ... 10,000; drho's
# full plans at N = 10 ... 1,000 and one drho decision at N = 10 ... 1,000; verify of a written
# lattice plan at N = 100 ... 10,000) and the drone-show check (two
# 1,000-UAV swarm cases planned with --assign by maql and drho, then verify), and writes both
# between the README's scale markers. Timings depend on the machine and its load: run it on a
# quiet machine. Expects a Release build in build/ (scripts/test.sh makes one).
#   bash scripts/scale-figures.sh            # regenerate the README block
#   REPETITIONS=3 bash scripts/scale-figures.sh
set -euo pipefail
cd "$(dirname "$0")/.."
begin='<!-- figures:scale:begin (scripts/scale-figures.sh writes this block) -->'
end='<!-- figures:scale:end -->'
grep -qF "$begin" README.md || { echo "scale-figures: README.md has no scale markers" >&2; exit 1; }
work=build/scale-figures
rm -rf "$work"
mkdir -p "$work"
block="$work/block.md"

cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
{
  echo "Measured by \`scripts/scale-figures.sh\` on $(nproc) cores ($cpu), $(date -u +%Y-%m-%d);"
  echo "medians of ${REPETITIONS:-5} runs; every plan includes its independent check. Tiled: paper cases"
  echo "side by side, the paper's density and 20 s missions (the default 0.05 s step, and 0.1 s in the"
  echo "family rows). Lattice: \`generate --preset lattice --transform rotate --seed 1\` (the paper's"
  echo "density, a 0.5 s step). Swarm: case 0 of seed 1 (a line to a sphere; its mission grows with N,"
  echo "a 0.5 s step), goals assigned inside the timing. One step per family keeps 10,000 UAVs within"
  echo "the mission-size bound (4e6 samples)."
  echo
  build/tau4d_scale_sweep --benchmark_repetitions="${REPETITIONS:-5}" --benchmark_color=false \
    2>/dev/null | sed -n '/<!-- scale sweep summary -->/,$p' | tail -n +2
} > "$block"

# Drone shows: 1,000 UAVs change formation, goals assigned, planned and verified.
build/tau4d generate --count 100 --seed 1 --out "$work/paper" >/dev/null 2>&1
build/tau4d train --cases "$work/paper" --out "$work/model.json" --quiet
build/tau4d generate --preset swarm --uavs 1000 --count 2 --seed 1 --out "$work/swarm" >/dev/null 2>&1
{
  echo
  echo "Drone-show formation changes (\`generate --preset swarm --uavs 1000 --seed 1\`, then"
  echo "\`plan --assign\` and \`verify\`; maql trained by the paper's protocol on paper cases):"
  echo
  echo "| case | planner | arrival | plan time | verify | min separation | max speed | cost/UAV |"
  echo "|---|---|---:|---:|---|---:|---:|---:|"
  for f in "$work"/swarm/*.json; do
    name=$(basename "$f" .json)
    arrival=$(grep -o '"time": *[0-9.]*' "$f" | tail -1 | grep -o '[0-9.]*$')
    for p in maql drho; do
      plan="$work/$name-$p.json"
      start=$(date +%s%N)
      code=0
      build/tau4d plan --scenario "$f" --planner "$p" --model "$work/model.json" --assign \
        --out "$plan" 2>"$work/err.txt" || code=$?
      tenths=$((($(date +%s%N) - start) / 100000000))
      verdict=ok
      build/tau4d verify --plan "$plan" --scenario "$f" >/dev/null 2>&1 || verdict=fails
      line=$(grep '^wrote' "$work/err.txt")
      sep=$(echo "$line" | sed -E 's/.*min separation ([0-9.]+) m.*/\1/')
      speed=$(echo "$line" | sed -E 's/.*max speed ([0-9.]+) m\/s.*/\1/')
      cost=$(echo "$line" | sed -E 's/.*cost_mean ([0-9.]+).*/\1/')
      printf '| %s | %s | %s s | %d.%d s | %s (plan exit %s) | %s m | %s m/s | %s |\n' \
        "$name" "$p" "$arrival" $((tenths / 10)) $((tenths % 10)) "$verdict" "$code" "$sep" \
        "$speed" "$cost"
    done
  done
} >> "$block"

bash scripts/readme-block.sh "$begin" "$end" "$block"
echo "scale-figures: README.md updated"
