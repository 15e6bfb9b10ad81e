#!/usr/bin/env bash
# The README's smoothing figures ("Flyable by default"): the paper's 95 test cases (seed 1, cases
# 5-99) evaluated by tau-MAQL, DRHO and fixed k without and with `"smoothing": true`, and the
# tau-MAQL plans of both flown by the quadrotor (`track`). Every figure is deterministic.
#   bash scripts/smoothing-figures.sh     # prints the figures (expects build/tau4d)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
bin=$root/build/tau4d
work=build/smoothing-figures
rm -rf "$work" && mkdir -p "$work" && cd "$work"
bash "$root/scripts/paper-model.sh" "$bin" .
echo '{"format": "tau4d.config/1"}' > raw.json
echo '{"format": "tau4d.config/1", "smoothing": true}' > smooth.json
for mode in raw smooth; do
  "$bin" evaluate --cases paper --model model.json --planners maql,drho,itaug --config $mode.json \
    --quiet --out eval-$mode.json >/dev/null
done
python3 - "$bin" <<'PY'
import glob, json, statistics, subprocess, sys
from concurrent.futures import ThreadPoolExecutor
tau4d = sys.argv[1]
rows = {m: json.load(open(f"eval-{m}.json")) for m in ("raw", "smooth")}
for planner in ("maql", "drho", "itaug"):
    raw, smooth = (rows[m]["planners"][planner] for m in ("raw", "smooth"))
    change = 100.0 * (smooth["cost_mean"] / raw["cost_mean"] - 1.0)
    print(f"{planner:6s} cost {raw['cost_mean']:.3f} -> {smooth['cost_mean']:.3f} ({change:+.2f} %), "
          f"verified {raw['cases_verified']} and {smooth['cases_verified']} of "
          f"{rows['raw']['cases']}, arrival error max {smooth['arrival_position_error_max']:.1e} m")
cases = sorted(glob.glob("paper/case-*.json"))[5:]
def fly(job):
    case, mode = job
    stem = case.split("/")[-1][:-5] + "-" + mode
    extra = ["--smooth"] if mode == "smooth" else []
    subprocess.run([tau4d, "plan", "--scenario", case, "--planner", "maql", "--model", "model.json",
                    "--threads", "1", "--out", stem + ".plan.json"] + extra,
                   check=False, capture_output=True)
    subprocess.run([tau4d, "track", "--plan", stem + ".plan.json", "--out", stem + ".track.json"],
                   check=True, capture_output=True)
    plan = json.load(open(stem + ".plan.json"))
    jerk = max(sum((a1 - a0) ** 2 for a0, a1 in zip(u["acceleration"][0], u["acceleration"][1])) ** 0.5
               / (u["t"][1] - u["t"][0]) for u in plan["uavs"])
    metrics = json.load(open(stem + ".track.json"))["metrics"]
    return mode, jerk, metrics["tracking_error_max"], metrics["arrival_time_error"]
with ThreadPoolExecutor(2) as pool:
    flown = list(pool.map(fly, [(c, m) for m in ("raw", "smooth") for c in cases]))
for mode in ("raw", "smooth"):
    mine = [f for f in flown if f[0] == mode]
    track, late = [f[2] for f in mine], [f[3] for f in mine]
    print(f"quadrotor {mode:6s}: first-step jerk max {max(f[1] for f in mine):.1f} m/s^3, "
          f"tracking error median {statistics.median(track):.4f} m max {max(track):.3f} m, "
          f"arrival-time error median {statistics.median(late):.4f} s max {max(late):.3f} s "
          f"({len(mine)} plans)")
PY
