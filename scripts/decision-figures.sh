#!/usr/bin/env bash
# The README's decision-time table: `tau4d_bench --benchmark_filter=MaqlDecisionInFlight` (the
# planner's `decide` timed over whole missions: the paper case and crossings round a sphere of 8
# and 16 UAVs, one-shot and with events, with the tests' small model, the paper-trained and the
# mix-trained one) run ROUNDS times, and as many times in turn with a previous release's
# benchmark when PREV (its build directory) is given, both on the same mix-trained model file.
# Per case it prints the minimum and the median of the rounds (this VM's speed varies by up to
# 2.6x over hours; the minimum is the quiet-machine figure). With IR=1 it adds callgrind's
# instructions per decision (small and mix models), which do not vary: the instructions of 3
# missions less those of 1, over 2 missions' decisions, counted inside MaqlPlanner::decide.
#   bash scripts/decision-figures.sh [PREV]      # ROUNDS=12 IR=1 to override; expects build/
# PREV is the build directory of another checkout, its tau4d_bench built, e.g.
#   git worktree add ../prev REV && cmake -S ../prev -B ../prev/build -DCMAKE_BUILD_TYPE=Release \
#     -DTAU4D_BUILD_BENCH=ON && cmake --build ../prev/build --target tau4d_bench
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
prev=${1:-}
work=build/decision-figures
if [ "${IR:-0}" = 1 ] && ! command -v valgrind >/dev/null; then
  echo "decision-figures: IR=1 needs valgrind (apt-get install valgrind)" >&2
  exit 2
fi
rm -rf "$work" && mkdir -p "$work"
bash scripts/mix-model.sh "$root/build/tau4d" "$work/mixed.json"
export TAU4D_BENCH_MIX_MODEL=$root/$work/mixed.json
python3 - "$root/build" "$prev" "$work" "${ROUNDS:-12}" "${IR:-0}" <<'PY'
import json, os, re, statistics, subprocess, sys
this, prev, work, rounds, with_ir = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5] == "1"
builds = {"this": this} | ({"previous": prev} if prev else {})
name = re.compile(r"event:(\d)/crossing:(\d+)/trained:(\d)")

def timed_round(build, r):
    out = f"{work}/{build}-{r}.json"
    subprocess.run([f"{builds[build]}/tau4d_bench", "--benchmark_filter=MaqlDecisionInFlight",
                    "--benchmark_format=json", f"--benchmark_out={out}"],
                   check=True, stdout=subprocess.DEVNULL)
    return {name.search(b["name"]).groups(): b["us_per_decision"]
            for b in json.load(open(out))["benchmarks"]}

def instructions(build, key):
    event, crossing, trained = key
    def run(reps):
        out = f"{work}/cg-{build}-{'-'.join(key)}-{reps}"
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                        "--toggle-collect=*MaqlPlanner::decide*", f"{builds[build]}/tau4d_bench",
                        f"--benchmark_filter=MaqlDecisionInFlight/event:{event}/crossing:{crossing}/trained:{trained}$",
                        "--benchmark_min_time=0.000001", f"--benchmark_repetitions={reps}",
                        "--benchmark_format=json", f"--benchmark_out={out}.json"],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        total = next(int(l.split()[1]) for l in open(out) if l.startswith("summary:"))
        decisions = json.load(open(f"{out}.json"))["benchmarks"][0]["decisions"]
        return total, decisions
    (three, decisions), (one, _) = run(3), run(1)
    return (three - one) / (2 * decisions)

times = {b: [] for b in builds}
for r in range(rounds):
    for b in builds:  # in turn, so that both builds see the same hours of the machine
        times[b].append(timed_round(b, r))
    print(f"decision-figures: round {r + 1} of {rounds}", file=sys.stderr)

cases = {"0": "paper, 5 UAVs", "8": "crossing round a sphere, 8 UAVs",
         "16": "crossing round a sphere, 16 UAVs"}
models = {"0": "tests' small model", "1": "paper-trained", "2": "mix-trained"}
def figure(b, crossing, trained):
    cells = []
    for event in "01":
        runs = [t[(event, crossing, trained)] for t in times[b]]
        cells.append(f"{min(runs):.1f} · {statistics.median(runs):.1f}")
    return " / ".join(cells) + " µs"
print(f"rounds: {rounds}; cells: one-shot / event, each the minimum · the median of the rounds")
for crossing in cases:
    for trained in models:
        row = [cases[crossing], models[trained]] + [figure(b, crossing, trained) for b in builds]
        if with_ir and trained != "1":
            row.append(" — ".join(" / ".join(f"{instructions(b, (e, crossing, trained)):,.0f}"
                                             for e in "01") for b in builds))
        print("| " + " | ".join(row) + " |")
PY
