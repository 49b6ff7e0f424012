"""Install.Package: the installed Python package, imported from the prefix, plans a mission."""

import os
import sys

import uavplan

prefix, mission = sys.argv[1], sys.argv[2]
location = os.path.realpath(uavplan.__file__)
assert location.startswith(os.path.realpath(prefix) + os.sep), f"imported from {location}"
m = uavplan.read_mission(mission)
p = uavplan.plan(m)
assert p.feasible and uavplan.verify(m, p).ok, uavplan.plan_to_json(p)
print(f"python: {location}: feasible plan, {p.summary.coarse_steps} macro moves, verify OK")
