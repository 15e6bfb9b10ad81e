"""Generate a case, plan it with each planner, check each plan independently, and print the
figures; then show that the checker catches a plan that was tampered with.

    PYTHONPATH=build/python python3 examples/python/plan_and_verify.py
"""
import tau4d

scenario = tau4d.generate("paper", seed=3, index=0)
for planner in ("itaug", "drho"):
    plan = tau4d.plan(scenario, planner=planner, smooth=True)
    report = tau4d.verify(plan, scenario)
    m = plan["metrics"]
    print(f"{planner:6s} status {plan['status']:10s} cost {m['cost_mean']:.3f}  "
          f"min separation {m['min_separation']:.3f} m  verified {report['ok']}")

plan["uavs"][0]["position"][-1][0] += 0.5  # half a metre off the last waypoint
report = tau4d.verify(plan, scenario)
print("tampered plan verified:", report["ok"], "-", report["violations"][0]["kind"])
