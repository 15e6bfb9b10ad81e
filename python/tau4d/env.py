"""A multi-agent environment for learning the coupling coefficients k, shaped like PettingZoo's
parallel API (without depending on PettingZoo).

Each agent is a UAV. One step is one decision instant of the simulation: at take-off, at each leg
start and every `decision_interval` seconds. The observation is the state vector of tau4d's
tau-MAQL (13 numbers: χ/L, Δv/v_max, v_T/v_max and sign·log1p|F_rep| per axis, then the
normalised time to go); the action is k per axis in [0.05, 0.45] (a number or three); the reward
is minus the Eq. 13 cost the agent accrued since the previous step. An agent terminates when it
has flown its last waypoint; truncation does not occur (missions have a fixed end).
"""
from collections.abc import Mapping

import numpy as _np

from . import _core
from ._inputs import as_scenario

OBSERVATION_SIZE = 13
ACTION_LOW, ACTION_HIGH = 0.05, 0.45


def _clipped(v):
    v = float(v)
    if not _np.isfinite(v):
        raise ValueError(f"an action's k must be finite, not {v}")
    return min(max(v, ACTION_LOW), ACTION_HIGH)


def _action(k):
    """k per axis, clipped to the action box: from a number or three (finite)."""
    if isinstance(k, (int, float)):
        v = _clipped(k)
        return [v, v, v]
    try:
        values = [_clipped(v) for v in _np.ravel(_np.asarray(k, dtype=float))]
    except (TypeError, ValueError) as e:
        raise ValueError(f"an action is k per axis: one number or three ({e})") from None
    if len(values) == 1:
        values *= 3
    if len(values) != 3:
        raise ValueError(f"an action is k per axis: one number or three, not {len(values)}")
    return values


class ParallelEnv:
    """env = ParallelEnv(scenario=sc) or ParallelEnv(preset="paper", seed=1, uavs=5).

    obs, infos = env.reset(seed)
    obs, rewards, terminations, truncations, infos = env.step({agent: k, ...})
    """

    metadata = {"name": "tau4d_parallel_v0"}

    def __init__(self, scenario=None, preset="paper", seed=1, index=0, uavs=5, obstacles=-1,
                 decision_interval=1.0, sample_dt=0.05):
        scenario = None if scenario is None else as_scenario(scenario)
        self._fixed = scenario
        self._preset, self._seed, self._index = preset, seed, index
        self._uavs, self._obstacles = uavs, obstacles
        self._decision_interval, self._sample_dt = float(decision_interval), float(sample_dt)
        self._episode = None
        self._scenario = scenario if scenario is not None else self._generate(seed)
        self._set_agents()
        self.agents = []

    def _set_agents(self):
        self.possible_agents = list(self._scenario.uav_ids)
        self._agent_index = {a: i for i, a in enumerate(self.possible_agents)}

    def _generate(self, seed):
        return _core.generate(self._preset, int(seed), int(self._index), int(self._uavs),
                              int(self._obstacles))

    def observation_space(self, agent):
        """Shape and bounds of an observation (unbounded reals; χ/L and Δv/v_max mostly in ±1)."""
        return {"shape": (OBSERVATION_SIZE,), "low": -_np.inf, "high": _np.inf}

    def action_space(self, agent):
        """Shape and bounds of an action: k per axis (a number applies to all three axes)."""
        return {"shape": (3,), "low": ACTION_LOW, "high": ACTION_HIGH}

    def reset(self, seed=None, options=None):
        """Starts an episode (a new case of the preset when `seed` is given and no scenario was
        fixed). Returns (observations of the deciding agents, infos)."""
        if seed is not None and self._fixed is None:
            self._scenario = self._generate(seed)
            self._set_agents()
        self._episode = _core.Episode(self._scenario, self._decision_interval, self._sample_dt)
        self._episode.take_costs()
        self.agents = list(self.possible_agents)
        return self._observations(), {a: {} for a in self.agents}

    def step(self, actions):
        """Applies k to the agents deciding now and runs to the next decision instant."""
        if self._episode is None:
            raise RuntimeError("call reset() first")
        if not isinstance(actions, Mapping):
            raise TypeError(f"actions must map agents to k, not {type(actions).__name__}")
        index = self._agent_index
        ks = {}
        for agent, k in actions.items():
            if agent not in index:
                raise ValueError(f"unknown agent {agent!r}")
            ks[index[agent]] = _action(k)
        self._episode.step(ks)
        costs = self._episode.take_costs()
        rewards = {a: -costs[index[a]] for a in self.agents}
        done = self._episode.done()
        terminations = {a: done or not self._episode.active(index[a]) for a in self.agents}
        truncations = {a: False for a in self.agents}
        infos = {a: {"time": self._episode.time()} for a in self.agents}
        self.agents = [a for a in self.agents if not terminations[a]]
        return self._observations(), rewards, terminations, truncations, infos

    def _observations(self):
        index = self._agent_index
        return {a: self._episode.observation(index[a]) for a in self._episode.deciding()}

    def metrics(self):
        """The finished episode's plan metrics (cost_mean, conflicts, per-UAV cost, ...)."""
        return self._episode.metrics()
