"""A multi-agent environment for learning the coupling coefficients k: PettingZoo's parallel API
(it passes pettingzoo.test.parallel_api_test where PettingZoo is installed, and does not depend on
it).

Each agent is a UAV. One step is one decision instant of the simulation: at take-off, at each leg
start and every `decision_interval` seconds. Every live agent gets its observation, the state
vector of tau4d's tau-MAQL (13 numbers: χ/L, Δv/v_max, v_T/v_max and sign·log1p|F_rep| per axis,
then the normalised time to go); `infos[agent]["deciding"]` says whether its action is used at
this instant (the others fly on with the k they have, and their actions are ignored). The action
is k per axis in [0.05, 0.45] (a number or three); an action outside that box is a ValueError.
The reward is minus the Eq. 13 cost the agent accrued since the previous step. An agent terminates
when it has flown its last waypoint; truncation does not occur (missions have a fixed end).
"""
from collections.abc import Mapping

import numpy as _np

from . import _core
from ._inputs import as_scenario
from .spaces import box as _box

OBSERVATION_SIZE = 13
ACTION_LOW, ACTION_HIGH = 0.05, 0.45
FRAME_SIZE = 256  # pixels of the rgb_array render's square top view


def _checked(v):
    v = float(v)
    if not (_np.isfinite(v) and ACTION_LOW <= v <= ACTION_HIGH):
        raise ValueError(f"an action's k must be in [{ACTION_LOW}, {ACTION_HIGH}], not {v}")
    return v


def _action(k):
    """k per axis, inside the action box: from a number or three."""
    if isinstance(k, (int, float)):
        v = _checked(k)
        return [v, v, v]
    try:
        values = [_checked(v) for v in _np.ravel(_np.asarray(k, dtype=float))]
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

    `scenario` is a Scenario, a path (str or os.PathLike) or a dict. render_mode None or
    "rgb_array" (render() then returns a FRAME_SIZE² top view, x east and y north).
    """

    metadata = {"name": "tau4d_parallel_v0", "render_modes": ["rgb_array"], "is_parallelizable": True}

    def __init__(self, scenario=None, preset="paper", seed=1, index=0, uavs=5, obstacles=-1,
                 decision_interval=1.0, sample_dt=0.05, render_mode=None):
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode must be None or one of {self.metadata['render_modes']}")
        self.render_mode = render_mode
        scenario = None if scenario is None else as_scenario(scenario)
        self._fixed = scenario
        self._preset, self._seed, self._index = preset, seed, index
        self._uavs, self._obstacles = uavs, obstacles
        self._decision_interval, self._sample_dt = float(decision_interval), float(sample_dt)
        self._episode = None
        self._frame_bounds = None
        self._scenario = scenario if scenario is not None else self._generate(seed)
        self._set_agents()
        self.agents = []

    def _set_agents(self):
        self.possible_agents = list(self._scenario.uav_ids)
        self._agent_index = {a: i for i, a in enumerate(self.possible_agents)}
        # One space object per agent, the same one on every call (PettingZoo checks this).
        self._observation_spaces = {a: _box(-_np.inf, _np.inf, (OBSERVATION_SIZE,))
                                    for a in self.possible_agents}
        self._action_spaces = {a: _box(ACTION_LOW, ACTION_HIGH, (3,)) for a in self.possible_agents}

    @property
    def unwrapped(self):
        return self

    @property
    def num_agents(self):
        return len(self.agents)

    @property
    def max_num_agents(self):
        return len(self.possible_agents)

    def _generate(self, seed):
        return _core.generate(self._preset, int(seed), int(self._index), int(self._uavs),
                              int(self._obstacles))

    def observation_space(self, agent):
        """A Box of 13 unbounded reals (χ/L and Δv/v_max mostly in ±1), float64."""
        return self._observation_spaces[agent]

    def action_space(self, agent):
        """A Box of k per axis in [0.05, 0.45], float64 (a number applies to all three axes)."""
        return self._action_spaces[agent]

    def reset(self, seed=None, options=None):
        """Starts an episode (a new case of the preset when `seed` is given and no scenario was
        fixed). Returns (observations of the deciding agents, infos)."""
        if seed is not None and self._fixed is None:
            self._scenario = self._generate(seed)
            self._set_agents()
        self._episode = _core.Episode(self._scenario, self._decision_interval, self._sample_dt)
        self._episode.take_costs()
        self.agents = list(self.possible_agents)
        if seed is not None:
            for a in self.possible_agents:  # spaces sample reproducibly from the seed
                self._action_spaces[a].seed(int(seed) + self._agent_index[a])
        self._frame_bounds = None
        return self._observations(), self._infos()

    def step(self, actions):
        """Applies k to the agents deciding now and runs to the next decision instant."""
        if self._episode is None:
            raise RuntimeError("call reset() first")
        if not isinstance(actions, Mapping):
            raise TypeError(f"actions must map agents to k, not {type(actions).__name__}")
        index = self._agent_index
        deciding = set(self._episode.deciding())
        ks = {}
        for agent, k in actions.items():
            if agent not in index:
                raise ValueError(f"unknown agent {agent!r}")
            k = _action(k)
            if agent in deciding:
                ks[index[agent]] = k
        self._episode.step(ks)
        costs = self._episode.take_costs()
        rewards = {a: -costs[index[a]] for a in self.agents}
        done = self._episode.done()
        terminations = {a: done or not self._episode.active(index[a]) for a in self.agents}
        truncations = {a: False for a in self.agents}
        # The agents of this step, those that terminated now included, get their observation.
        observations, infos = self._observations(), self._infos()
        self.agents = [a for a in self.agents if not terminations[a]]
        return observations, rewards, terminations, truncations, infos

    def _observations(self):
        index = self._agent_index
        return {a: _np.asarray(self._episode.observation(index[a]), dtype=_np.float64)
                for a in self.agents}

    def _infos(self, agents=None):
        deciding = set(self._episode.deciding())
        return {a: {"time": self._episode.time(), "deciding": a in deciding}
                for a in (self.agents if agents is None else agents)}

    def state(self):
        """The global state: every UAV's position, velocity and acceleration (ENU), (N·9,)."""
        if self._episode is None:
            raise RuntimeError("call reset() first")
        return _np.ravel(self._episode.states())

    def render(self):
        """None without a render_mode; "rgb_array": a (FRAME_SIZE, FRAME_SIZE, 3) uint8 top view
        of the UAVs (blue), their R_safe, and the obstacles (grey)."""
        if self.render_mode is None or self._episode is None:
            return None
        states = self._episode.states()
        obstacles = _np.asarray(self._scenario.obstacles, dtype=float).reshape(-1, 4)
        if self._frame_bounds is None:  # the episode's frame: starts and obstacles, padded
            points = _np.vstack([states[:, :2], obstacles[:, :2] + obstacles[:, 3:4],
                                 obstacles[:, :2] - obstacles[:, 3:4]])
            low, high = points.min(axis=0), points.max(axis=0)
            pad = max(10.0, 0.25 * float((high - low).max()))
            centre, half = (low + high) / 2.0, float((high - low).max()) / 2.0 + pad
            self._frame_bounds = (centre - half, 2.0 * half)
        origin, extent = self._frame_bounds
        frame = _np.full((FRAME_SIZE, FRAME_SIZE, 3), 255, dtype=_np.uint8)
        ys, xs = _np.mgrid[0:FRAME_SIZE, 0:FRAME_SIZE]
        world_x = origin[0] + (xs + 0.5) / FRAME_SIZE * extent
        world_y = origin[1] + (FRAME_SIZE - ys - 0.5) / FRAME_SIZE * extent
        for x, y, _, r in obstacles:
            frame[(world_x - x) ** 2 + (world_y - y) ** 2 <= r * r] = (150, 150, 150)
        dot = max(self._scenario.r_safe / 2.0, 1.5 * extent / FRAME_SIZE)
        for x, y in states[_np.array([self._episode.active(i) for i in range(len(states))]), :2]:
            frame[(world_x - x) ** 2 + (world_y - y) ** 2 <= dot * dot] = (25, 110, 230)
        return frame

    def close(self):
        """Ends the episode (its simulation is freed); reset() starts another."""
        self._episode = None
        self.agents = []

    def metrics(self):
        """The finished episode's plan metrics (cost_mean, conflicts, per-UAV cost, ...)."""
        return self._episode.metrics()
