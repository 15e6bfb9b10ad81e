#!/usr/bin/env bash
# The README's DDS fleet figures: an 8-UAV fleet against the in-process plan, the kill and drop
# runs, and a 32-agent fleet at 10 decisions per second with each agent's CPU time.
#   bash scripts/fleet-figures.sh      # prints the measured lines (expects build/tau4d)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=$PWD/build/tau4d
work=build/fleet-figures
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$bin" generate --count 1 --seed 7 --uavs 8 --out c8 >/dev/null
"$bin" generate --preset tiled --uavs 32 --count 1 --seed 1 --out t32 >/dev/null
"$bin" train --cases c8 --first 1 --episodes 50 --quiet --out model.json
echo '{"format": "tau4d.config/1", "decision_interval": 0.1}' > ten-per-second.json

# Largest position difference between two plans over every sample (m), and the survivors' worst
# arrival error (m), from the plan files.
compare() {
  python3 - "$1" "$2" <<'PY'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
d = max(abs(p - q) for x, y in zip(a["uavs"], b["uavs"])
        for s, t in zip(x["position"], y["position"]) for p, q in zip(s, t))
print(f"{d:.1e}")
PY
}
arrival() {
  python3 - "$1" "$2" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
e = max(u["metrics"]["arrival_position_error"] for u in p["uavs"] if u["id"] != sys.argv[2])
print(f"{e:.1e} m, conflicts {p['metrics']['uav_conflicts']}, status {p['status']}")
PY
}
sc=c8/case-000.json
for planner in "itaug" "maql --model model.json"; do
  name=${planner%% *}
  "$bin" plan --scenario $sc --planner $planner --out plan-$name.json 2>/dev/null || true
  "$bin" fleet --quiet --scenario $sc --planner $planner --out fleet-$name.json 2>fleet-$name.log || true
  echo "8 agents, $name: fleet vs in-process max position difference $(compare fleet-$name.json plan-$name.json) m; $(grep '^fleet:' fleet-$name.log)"
  "$bin" fleet --quiet --scenario $sc --planner $planner --kill uav3@5 --out kill-$name.json 2>/dev/null || true
  echo "8 agents, $name, uav3 killed at 5 s: survivors' arrival error $(arrival kill-$name.json uav3)"
  "$bin" fleet --quiet --scenario $sc --planner $planner --drop 0.2 --out drop-$name.json 2>/dev/null || true
  echo "8 agents, $name, 20 % dropped: arrival error $(arrival drop-$name.json none)"
done
for planner in itaug drho; do
  "$bin" fleet --quiet --scenario t32/tiled-32-000.json --planner $planner --config ten-per-second.json \
    --out fleet32-$planner.json 2>fleet32-$planner.log || true
  echo "32 agents, $planner at 10 decisions/s: $(grep '^fleet:' fleet32-$planner.log); $(arrival fleet32-$planner.json none)"
done
