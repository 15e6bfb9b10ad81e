#!/usr/bin/env python3
"""The installed headers are the public line: each includes only the standard library, Eigen and
other installed tau4d headers (no Boost, TBB, NLopt, nlohmann or DDS type leaks into a user's
build), and the internal headers are not installed. Usage: check-public-headers.py PREFIX"""
import pathlib
import re
import sys

prefix = pathlib.Path(sys.argv[1]) / "include"
headers = sorted(prefix.glob("tau4d/**/*.hpp"))
installed = {h.relative_to(prefix).as_posix() for h in headers}
problems = []
for h in headers:
    for n, line in enumerate(h.read_text().splitlines(), 1):
        m = re.match(r'\s*#\s*include\s*([<"])([^>"]+)[>"]', line)
        if not m:
            continue
        name = m.group(2)
        if name.startswith("tau4d/"):
            if name not in installed:
                problems.append(f"{h}:{n}: includes {name}, which is not installed")
        elif name.startswith("Eigen/") or "/" not in name and "." not in name:
            continue  # Eigen and the standard library
        else:
            problems.append(f"{h}:{n}: includes {name}, a dependency users do not get")
for internal in ("tau4d/dynamics/flight_loop.hpp", "tau4d/fleet/fleet.hpp"):
    if internal in installed:
        problems.append(f"{internal} is internal but installed")
for p in problems:
    print(p, file=sys.stderr)
if problems:
    sys.exit(1)
print(f"check-public-headers: {len(headers)} installed headers, standard library and Eigen only")
