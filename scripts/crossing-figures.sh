#!/usr/bin/env bash
# The README's crossing benchmark: antipodal swaps (`generate --preset crossing`, case 0 of seed 1)
# of N = 8 ... 128 UAVs, without and with a central sphere, the start sphere grown with N beyond
# 32 so that the spacing on it stays as at N = 32 on 10 m (radius 10·sqrt(N/32)), and the preset's
# own 10 m sphere at N = 128. Every planner configuration plans each case once (the built-in
# model for maql); the table gives the wall time of `plan` (its independent check included),
# whether `verify` passes, the minimum separation and the mean Eq. 13 cost. Timings depend on the
# machine and its load. Expects a Release build in build/.
#   bash scripts/crossing-figures.sh         # regenerate the README block
#   SIZES="8 16" bash scripts/crossing-figures.sh --print   # print the block only
set -euo pipefail
cd "$(dirname "$0")/.."
begin='<!-- figures:crossing:begin (scripts/crossing-figures.sh writes this block) -->'
end='<!-- figures:crossing:end -->'
grep -qF "$begin" README.md || { echo "crossing-figures: README.md has no crossing markers" >&2; exit 1; }
work=build/crossing-figures
rm -rf "$work" && mkdir -p "$work"
python3 - "$work" "${SIZES:-8 16 32 64 128}" > "$work/block.md" <<'PY'
import json, math, os, subprocess, sys, time
work, sizes = sys.argv[1], [int(n) for n in sys.argv[2].split()]
tau4d = "build/tau4d"
configs = [("itaug", ["--planner", "itaug"]), ("itaug + repair", ["--planner", "itaug", "--repair"]),
           ("maql", ["--planner", "maql"]), ("maql + repair", ["--planner", "maql", "--repair"]),
           ("drho", ["--planner", "drho"]), ("drho + repair", ["--planner", "drho", "--repair"])]
cases = [(n, o, 10.0 * max(1.0, math.sqrt(n / 32))) for n in sizes for o in (0, 1)]
if 128 in sizes:
    cases += [(128, o, 10.0) for o in (0, 1)]
cells = {}
for n, o, radius in cases:
    out = f"{work}/n{n}-o{o}-r{radius:g}"
    subprocess.run([tau4d, "generate", "--preset", "crossing", "--uavs", str(n), "--obstacles",
                    str(o), "--radius", f"{radius:g}", "--count", "1", "--seed", "1", "--out", out],
                   check=True, capture_output=True)
    scenario = f"{out}/crossing-000.json"
    for name, args in configs:
        plan = f"{out}/{name.replace(' + ', '-')}.plan.json"
        start = time.monotonic()
        subprocess.run([tau4d, "plan", "--scenario", scenario, "--out", plan] + args,
                       capture_output=True)  # exit 3 (no safe plan) is what the table reports
        seconds = time.monotonic() - start
        verified = subprocess.run([tau4d, "verify", "--plan", plan, "--scenario", scenario],
                                  capture_output=True).returncode == 0
        metrics = json.load(open(plan))["metrics"]
        cells[(n, o, radius, name)] = (seconds, verified, metrics["min_separation"],
                                       metrics["cost_mean"])
cpu = next(l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name"))
print(f"Measured by `scripts/crossing-figures.sh` on {os.cpu_count()} cores ({cpu}), "
      f"{time.strftime('%Y-%m-%d', time.gmtime())}; one run each. A cell is the wall time of `plan` "
      "in seconds (its check included) and ✓ when `verify` passes, ✘ when not; below it, the "
      "minimum separation (m) and the mean cost of each plan with repair.")
print()
print("| N | start radius | sphere | " + " | ".join(name for name, _ in configs) + " |")
print("|---:|---:|---|" + "---:|" * len(configs))
for n, o, radius in cases:
    row = [f"{cells[(n, o, radius, name)][0]:.2f} {'✓' if cells[(n, o, radius, name)][1] else '✘'}"
           for name, _ in configs]
    print(f"| {n} | {radius:.1f} m | {'yes' if o else 'no'} | " + " | ".join(row) + " |")
print()
repaired = [name for name, _ in configs if name.endswith("repair")]
print("| N | start radius | sphere | " +
      " | ".join(f"{name}: min sep, cost" for name in repaired) + " |")
print("|---:|---:|---|" + "---:|" * len(repaired))
for n, o, radius in cases:
    row = [f"{cells[(n, o, radius, name)][2]:.2f}, {cells[(n, o, radius, name)][3]:.1f}"
           for name in repaired]
    print(f"| {n} | {radius:.1f} m | {'yes' if o else 'no'} | " + " | ".join(row) + " |")
PY
if [ "${1:-}" = "--print" ]; then cat "$work/block.md"; exit 0; fi
bash scripts/readme-block.sh "$begin" "$end" "$work/block.md"
echo "crossing-figures: README.md updated"
