#!/usr/bin/env bash
# The README's event-decision figures: the paper-trained tau-MAQL model (the paper's 100 cases of
# seed 1, trained on the first 5 as `tau4d paper` does) one-shot and with event decisions, and
# DRHO, on the paper's 95 test cases and on 30 held-out antipodal crossings (4, 8 and 16 UAVs,
# with and without a central sphere, seed 11), each without and with `--repair`; then the model
# trained on the campaign's mix with configs/train-mixed.json (the traffic input, the shield in
# training, a second set of networks for groups of more than 5 UAVs), one-shot and with events.
# Costs are deterministic; decision times are not.
#   bash scripts/event-figures.sh      # prints the table rows (expects build/tau4d)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
bin=$root/build/tau4d
work=build/event-figures
rm -rf "$work" && mkdir -p "$work" && cd "$work"
bash "$root/scripts/paper-model.sh" "$bin" .
bash "$root/scripts/mix-model.sh" "$bin" mixed.json
bash "$root/scripts/crossing-cases.sh" "$bin" .
python3 - "$bin" <<'PY'
import glob, json, statistics, subprocess, sys
from concurrent.futures import ThreadPoolExecutor
tau4d = sys.argv[1]
runs = {"one-shot": ["--planner", "maql", "--model", "model.json", "--decisions", "one-shot"],
        "event": ["--planner", "maql", "--model", "model.json", "--decisions", "event"],
        "drho": ["--planner", "drho"],
        "one-shot, mix-trained": ["--planner", "maql", "--model", "mixed.json", "--decisions", "one-shot"],
        "event, mix-trained": ["--planner", "maql", "--model", "mixed.json", "--decisions", "event"]}
runs.update({name + " + repair": args + ["--repair"] for name, args in list(runs.items())})
def plan(job):
    case, name = job
    out = f"{case}.{name.replace(' + ', '-').replace(', ', '-')}.plan.json"
    subprocess.run([tau4d, "plan", "--scenario", case, "--out", out, "--threads", "1"] + runs[name],
                   capture_output=True)  # exit 3 (a limit broken) is counted below
    m = json.load(open(out))
    return name, m["metrics"]["cost_mean"], m["status"] == "ok", m["metrics"]["decisions"]
for label, pattern in (("paper, 95 test cases", "paper/case-*.json"),
                       ("crossings, 30 held out", "crossing/*/*.json")):
    cases = sorted(glob.glob(pattern))
    if label.startswith("paper"):
        cases = cases[5:]
    with ThreadPoolExecutor(2) as pool:
        rows = list(pool.map(plan, [(c, n) for c in cases for n in runs]))
    for name in runs:
        reference = "drho + repair" if name.endswith("repair") else "drho"
        drho = statistics.mean(r[1] for r in rows if r[0] == reference)
        mine = [r for r in rows if r[0] == name]
        cost = statistics.mean(r[1] for r in mine)
        print(f"| {label} | {name} | {cost:.2f} | {statistics.median(r[1] for r in mine):.2f} | "
              f"{cost / drho:.2f} | {sum(not r[2] for r in mine)} of {len(mine)} | "
              f"{sum(r[3] for r in mine) / len(mine):.1f} |")
PY
