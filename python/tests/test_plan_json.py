"""plan_to_json(plan(...)) is the plan file `uavplan plan` writes, byte for byte."""

import os
import tempfile
import unittest

import uavplan
from support import SMALL_MISSION, TestCase, data, run_cli

# (mission, CLI flags, plan() keywords): every coarse method, full and coarse-only plans.
CASES = [
    (SMALL_MISSION, [], {}),
    (SMALL_MISSION, ["--coarse", "exact", "--fine", "exact", "--seed", "5"],
     {"coarse": "exact", "fine": "exact", "seed": 5}),
    (data("default.json"), ["--coarse-only"], {"coarse_only": True}),
    (data("default.json"), ["--coarse-only", "--coarse", "exact"],
     {"coarse_only": True, "coarse": "exact"}),
    (data("fig4.json"), ["--coarse-only", "--coarse", "exact"],
     {"coarse_only": True, "coarse": "exact"}),
    (data("fixtures", "coarse-only.json"), ["--coarse-only"], {"coarse_only": True}),
    (data("fixtures", "coarse-only.json"), ["--coarse-only", "--coarse", "energy", "--seed", "3"],
     {"coarse_only": True, "coarse": "energy", "seed": 3}),
    (data("default.json"), [], {}),
]


class PlanJsonTest(TestCase):
    def test_same_bytes_as_the_cli(self):
        with tempfile.TemporaryDirectory() as d:
            for i, (mission, flags, kw) in enumerate(CASES):
                with self.subTest(mission=os.path.basename(mission), flags=" ".join(flags)):
                    out = os.path.join(d, f"plan-{i}.json")
                    code, _, err = run_cli("plan", mission, "-o", out, "--quiet", *flags)
                    self.assertIn(code, (0, 1), err)
                    with open(out, "rb") as f:
                        cli = f.read()
                    p = uavplan.plan(uavplan.read_mission(mission), **kw)
                    self.assertEqual(uavplan.plan_to_json(p).encode("utf-8"), cli)
                    self.assertEqual(p.feasible, code == 0)

    def test_default_seed_is_the_missions(self):
        # coarse-only.json says "seed": 7; the CLI without --seed uses it, and so does plan().
        m = uavplan.read_mission(data("fixtures", "coarse-only.json"))
        self.assertEqual(m.seed, 7)
        self.assertEqual(uavplan.plan(m, coarse_only=True).seed, 7)
        self.assertEqual(uavplan.plan(m, seed=2, coarse_only=True).seed, 2)


if __name__ == "__main__":
    unittest.main()
