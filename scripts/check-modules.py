#!/usr/bin/env python3
"""The module graph of docs/DESIGN.md, checked on every include: a module's headers
(include/tau4d/M/) and sources (src/M/) include only its own headers and those of the modules it
depends on. In particular the oracle (plan) knows nothing of the simulation."""
import pathlib
import re
import sys

DEPENDS = {
    "core": [],
    "guidance": ["core"],
    "problem": ["core", "guidance"],
    "plan": ["core", "problem"],
    "sim": ["core", "guidance", "problem", "plan"],
    "learning": ["core"],
    "dynamics": ["core"],
    "planners": ["sim", "learning"],
    "experiments": ["planners", "dynamics"],
    "io": ["planners"],
    "results": ["io", "experiments"],
    "fleet": ["io"],
}


def closure(m, seen=None):
    seen = set() if seen is None else seen
    for d in DEPENDS[m]:
        if d not in seen:
            seen.add(d)
            closure(d, seen)
    return seen


root = pathlib.Path(__file__).resolve().parent.parent
problems = []
for m in DEPENDS:
    allowed = closure(m) | {m}
    files = list((root / "include" / "tau4d" / m).glob("*.hpp")) + list((root / "src" / m).glob("*.[ch]pp"))
    for f in files:
        for n, line in enumerate(f.read_text().splitlines(), 1):
            hit = re.match(r'\s*#\s*include\s*"tau4d/([a-z_]+)/', line)
            if hit and hit.group(1) not in allowed:
                problems.append(f"{f.relative_to(root)}:{n}: {m} includes {hit.group(1)}")
for p in problems:
    print(p, file=sys.stderr)
if problems:
    sys.exit(1)
print(f"check-modules: {len(DEPENDS)} modules, every include along the graph")
