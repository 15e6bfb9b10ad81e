"""What the module's entry points accept: a Scenario, a path or a dict, as the CLI reads files."""
import json as _json
import os as _os

from ._core import Scenario, load_scenario, parse_scenario


def as_scenario(scenario):
    """A Scenario from a Scenario, a path (str or os.PathLike) or a dict of tau4d.scenario/1.

    A path is read and a dict parsed as the CLI reads a file (ValueError naming the field)."""
    if isinstance(scenario, Scenario):
        return scenario
    if isinstance(scenario, dict):
        return parse_scenario(_json.dumps(scenario), "<dict>")
    if isinstance(scenario, (str, _os.PathLike)):
        return load_scenario(_os.fspath(scenario))
    raise TypeError("scenario: expected a Scenario, a path or a dict, not "
                    + type(scenario).__name__)


def _plan_text(plan):
    """JSON text of a plan given as a dict, JSON text or a path to a plan file."""
    if isinstance(plan, dict):
        return _json.dumps(plan)
    if isinstance(plan, _os.PathLike) or (isinstance(plan, str) and not plan.lstrip().startswith("{")):
        with open(_os.fspath(plan), encoding="utf-8") as f:
            return f.read()
    if isinstance(plan, str):
        return plan
    raise TypeError("plan: expected a dict, JSON text or a path, not " + type(plan).__name__)
