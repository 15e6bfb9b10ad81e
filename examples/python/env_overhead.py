"""What the Python layer adds to one environment step: the same paper case (5 UAVs, seed 1,
index 5) that the C++ benchmark BM_SteppedEpisodePerDecision drives, stepped through ParallelEnv
at fixed k = 0.3. Prints the median time per step over `--repeats` episodes.

    PYTHONPATH=build/python python3 examples/python/env_overhead.py [--repeats 20]
"""
import argparse
import statistics
import time

import tau4d


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=20)
    args = parser.parse_args()
    scenario = tau4d.generate("paper", seed=1, index=5)
    per_step = []
    for _ in range(args.repeats):
        env = tau4d.ParallelEnv(scenario=scenario)
        start = time.perf_counter()
        obs, _ = env.reset()
        steps = 0
        while env.agents:
            obs, *_ = env.step({agent: 0.3 for agent in obs})
            steps += 1
        per_step.append((time.perf_counter() - start) / steps)
    print(f"{steps} steps per episode, median {statistics.median(per_step) * 1e6:.1f} us per step")


if __name__ == "__main__":
    main()
