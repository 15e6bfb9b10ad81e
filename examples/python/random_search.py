"""A random-search baseline over k in a few lines: sample coefficients from the action box, score
each by its mean Eq. 13 cost on a few training cases through the environment, keep the best, and
compare it on held-out cases with the paper's fixed k = 0.3.

    PYTHONPATH=build/python python3 examples/python/random_search.py [--samples 40]
"""
import argparse

import numpy as np

import tau4d


def episode_cost(scenario, k):
    env = tau4d.ParallelEnv(scenario=scenario)
    obs, _ = env.reset()
    while env.agents:
        obs, *_ = env.step({agent: k for agent in obs})
    return env.metrics()["cost_mean"]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--samples", type=int, default=40)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    train = [tau4d.generate("paper", seed=args.seed, index=i) for i in range(3)]
    test = [tau4d.generate("paper", seed=args.seed, index=i) for i in range(3, 8)]
    best_k, best_cost = None, np.inf
    for _ in range(args.samples):
        k = rng.uniform(0.05, 0.45, size=3)
        cost = np.mean([episode_cost(sc, k) for sc in train])
        if cost < best_cost:
            best_k, best_cost = k, cost
    searched = np.mean([episode_cost(sc, best_k) for sc in test])
    fixed = np.mean([episode_cost(sc, np.full(3, 0.3)) for sc in test])
    print(f"best k {np.round(best_k, 3)}: held-out mean cost {searched:.3f} "
          f"(fixed k = 0.3: {fixed:.3f})")


if __name__ == "__main__":
    main()
