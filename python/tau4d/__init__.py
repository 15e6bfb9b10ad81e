"""tau4d: exact-time 4D trajectories for UAV fleets (I-tau-G guidance, tau-MAQL, I-tau-GDRHO).

The C++ library from Python: the I-tau-G closed form, scenarios, the planners, the independent
plan check, the tau-MAQL learner, and a multi-agent environment (ParallelEnv) shaped like
PettingZoo's parallel API. Bad input raises ValueError with the CLI's message.

    import tau4d
    sc = tau4d.generate("paper", seed=1, index=0)
    plan = tau4d.plan(sc, planner="itaug", k=(0.3, 0.3, 0.3))
    print(plan["status"], plan["metrics"]["cost_mean"])
"""
import json as _json
import pathlib as _pathlib

import numpy as _np

try:
    from . import _core
except ImportError as _missing:  # the pure-Python folder without the built extension
    raise ImportError(
        "tau4d's C++ extension tau4d._core is not built or not on the path: configure tau4d with "
        "cmake -DTAU4D_PYTHON=ON (the default where pybind11-dev, python3-dev and python3-numpy "
        "are installed), build it, and import tau4d from build/python (PYTHONPATH=build/python), "
        "not from the source folder python/") from _missing
from ._core import Model, Scenario, load_model, load_scenario, parse_model, parse_scenario
from ._inputs import _plan_text, as_scenario
from . import spaces
from .env import ParallelEnv

__version__ = _core.__version__

__all__ = ["Model", "ParallelEnv", "Scenario", "campaign", "campaign_case", "default_model", "generate", "itaug_axis", "itaug_trajectory",
           "load_model", "load_scenario", "parse_model", "parse_scenario", "plan", "train",
           "verify", "as_scenario", "__version__"]


def itaug_axis(x0, v0, x_goal, v_goal, duration, k, times):
    """One I-tau-G axis from (x0, v0) to (x_goal, v_goal) in `duration` s with coefficient k.

    Returns (position, velocity, acceleration, k_executed): three numpy arrays at `times` (s since
    the start, clamped to [0, duration]) and the k flown after the feasibility cap.
    """
    return _core.itaug_axis(float(x0), float(v0), float(x_goal), float(v_goal), float(duration),
                            float(k), _np.atleast_1d(_np.asarray(times, dtype=float)))


def itaug_trajectory(start_position, start_velocity, goal_position, goal_velocity, duration, k,
                     times):
    """The 3-D I-tau-G trajectory (three axes, k per axis) at `times`.

    Returns a dict: "position", "velocity", "acceleration" as (n, 3) arrays and "k" executed.
    """
    return _core.itaug_trajectory(start_position, start_velocity, goal_position, goal_velocity,
                                  float(duration), k, _np.atleast_1d(_np.asarray(times, dtype=float)))


def generate(preset="paper", seed=1, index=0, uavs=5, obstacles=-1, spacing=None, transform="",
             radius=None):
    """Case `index` of a preset family (paper, dense, crossing, swarm, tiled, fixedwing, lattice) as a Scenario.

    Same seed and index, same case as `tau4d generate`. obstacles=-1 keeps the preset's count.
    lattice only: spacing (m, default the paper's density) and transform (rotate, shrink, shift or
    transpose; default drawn per case), as `--spacing` and `--transform`. crossing only: radius
    (m, default 10), as `--radius`.
    """
    return _core.generate(preset, int(seed), int(index), int(uavs), int(obstacles),
                          None if spacing is None else float(spacing), str(transform),
                          None if radius is None else float(radius))


def campaign_case(preset="mixed", seed=1, index=0):
    """Case `index` of `tau4d campaign --preset P --seed S` as (Scenario, class).

    preset: paper, dense, crossing or mixed; class is the case's class (mixed draws one of the
    other three). Reproduces a campaign record's case, e.g. to plan it again by hand.
    """
    return _core.campaign_case(str(preset), int(seed), int(index))


def plan(scenario, planner="itaug", k=(0.3, 0.3, 0.3), model=None, repair=False, smooth=False,
         sample_dt=None, decisions="", assign=False):
    """Plans every UAV of `scenario` and checks the plan, like `tau4d plan`.

    planner: "itaug" (fixed k), "maql" or "drho". maql without `model` takes the built-in default
    model (default_model()) with event decisions, as `tau4d plan`. decisions (maql): "one-shot"
    or "event" (`plan --decisions`; "" keeps the model's). Returns the plan as a dict
    (tau4d.plan/1: "status", "metrics", "uavs" with "t", "position", ... per UAV, "violations";
    maql plans also "decisions", the mode they ran). sample_dt: None keeps the configuration's,
    else in [0.005, 1] s as `plan --sample-dt`. assign: interchangeable UAVs exchange goals
    first, as `plan --assign` (the plan's "assignment" lists them).
    """
    dt = None if sample_dt is None else float(sample_dt)
    if planner == "maql" and model is None and _DEFAULT_MODEL.is_file():
        model = default_model()
        decisions = decisions or "event"
    text, _status = _core.plan(as_scenario(scenario), planner, _np.asarray(k, dtype=float), model,
                               bool(repair), bool(smooth), dt, str(decisions), bool(assign))
    return _json.loads(text)


_DEFAULT_MODEL = _pathlib.Path(__file__).with_name("default-model.json")


def default_model():
    """The built-in default tau-MAQL model (trained by the build, scripts/mix-model.sh), or None
    where the package was built without it (-DTAU4D_DEFAULT_MODEL=OFF)."""
    return load_model(str(_DEFAULT_MODEL)) if _DEFAULT_MODEL.is_file() else None


def verify(plan, scenario=None):
    """The independent check of a plan (a dict or JSON text), like `tau4d verify`.

    Trusts nothing the plan says about itself; checks against `scenario`, or the facts the plan
    carries. Returns {"ok": bool, "violations": [{"uav", "time", "kind", "limit", "value", ...}]}.
    """
    text = _plan_text(plan)
    sc = None if scenario is None else as_scenario(scenario)
    violations = _json.loads(_core.verify(text, sc))
    return {"ok": not violations, "violations": violations}


def train(cases, episodes=200, seed=1):
    """Trains tau-MAQL on `cases` (Scenarios, one after another) and returns the Model."""
    return _core.train(list(cases), int(episodes), int(seed))


def campaign(preset="mixed", count=20, seed=1, planners=("itaug",), model=None, repair=False,
             threads=0):
    """A campaign like `tau4d campaign` (one process): generated cases of a class (paper, dense,
    crossing, mixed), each planned by each planner and verified independently.

    Returns one dict per (case, planner), in order: "case", "name", "class", "planner", "uavs",
    "exit" (0 ok, 3 not), "verified", "violations" (kind -> count), "cost_mean", "plan_seconds".
    The records do not depend on `threads` (0: all cores).
    """
    return _core.campaign(preset, int(count), int(seed), list(planners), model, bool(repair),
                          int(threads))
