#!/usr/bin/env bash
# The README's spread of the learned policies over training seeds: the paper-trained model (the
# paper's first 5 cases of seed 1, 200 episodes, as `tau4d paper` trains it) and the mix-trained
# one (the campaign's mix, case seed 7, first 300 cases, 5 episodes, configs/train-mixed.json),
# each trained with seeds 1, 2, 3, 6 and 7 and planned one-shot and with events on the held-out
# cases of scripts/event-figures.sh: the paper's 95 test cases and the 30 crossings of seed 11.
# Costs are deterministic; some 10 minutes on 2 cores.
#   bash scripts/seed-figures.sh      # prints the table rows (expects build/tau4d)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
bin=$root/build/tau4d
work=build/seed-figures
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$bin" generate --count 100 --seed 1 --out paper >/dev/null
bash "$root/scripts/crossing-cases.sh" "$bin" .
seeds="1 2 3 6 7"
for s in $seeds; do
  "$bin" train --cases paper --first 5 --episodes 200 --seed $s --quiet --out paper-$s.json
  bash "$root/scripts/mix-model.sh" "$bin" mixed-$s.json $s
done
python3 - "$bin" $seeds <<'PY'
import glob, json, os, statistics, subprocess, sys
from concurrent.futures import ThreadPoolExecutor
tau4d, seeds = sys.argv[1], sys.argv[2:]
def plan(job):
    case, model, mode = job
    out = f"plans/{model}-{mode}-{case.replace('/', '-')}"
    subprocess.run([tau4d, "plan", "--scenario", case, "--out", out, "--threads", "1",
                    "--planner", "maql", "--model", f"{model}.json", "--decisions", mode],
                   capture_output=True)  # exit 3 (a limit broken) is counted below
    m = json.load(open(out))
    return m["metrics"]["cost_mean"], m["status"] == "ok"
os.makedirs("plans", exist_ok=True)
sets = (("paper, 95 test cases", sorted(glob.glob("paper/case-*.json"))[5:]),
        ("crossings, 30 held out", sorted(glob.glob("crossing/*/*.json"))))
for label, cases in sets:
    for kind, name in (("paper", "paper-trained"), ("mixed", "mix-trained")):
        for mode in ("one-shot", "event"):
            costs, over = [], []
            for s in seeds:
                with ThreadPoolExecutor(2) as pool:
                    rows = list(pool.map(plan, [(c, f"{kind}-{s}", mode) for c in cases]))
                costs.append(statistics.mean(r[0] for r in rows))
                over.append(sum(not r[1] for r in rows))
            print(f"| {label} | {mode}, {name} | {statistics.mean(costs):.2f} ± "
                  f"{statistics.stdev(costs):.2f} | {' / '.join(f'{c:.2f}' for c in costs)} | "
                  f"{statistics.mean(over):.1f} of {len(cases)} |")
PY
