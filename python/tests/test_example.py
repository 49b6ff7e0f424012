"""python/examples/q_learning.py runs and its learned policy is never better than the oracle."""

import os
import re
import subprocess
import sys
import unittest

from support import SOURCE_DIR, TestCase, data

EXAMPLE = os.path.join(SOURCE_DIR, "python", "examples", "q_learning.py")


def run_example(*args):
    p = subprocess.run([sys.executable, EXAMPLE, *args], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True, check=False)
    if p.returncode != 0:
        raise AssertionError(f"example failed ({p.returncode}):\n{p.stdout}{p.stderr}")
    m = re.search(r"^result (.*)$", p.stdout, re.M)
    if not m:
        raise AssertionError(f"no result line:\n{p.stdout}")
    return {k: float(v) if "." in v else (v if not v.lstrip("-").isdigit() else int(v))
            for k, v in (kv.split("=") for kv in m.group(1).split())}


class ExampleTest(TestCase):
    def check(self, r):
        self.assertGreater(r["oracle_moves"], 0)
        if r["reached"]:
            self.assertGreaterEqual(r["learned_moves"], r["oracle_moves"])
            if r["mode"] == "energy":  # returns are -seconds: nobody beats the optimum
                self.assertLessEqual(r["learned_return"], r["oracle_return"] + 1e-6)
        self.assertLessEqual(r["agree"], r["decisions"])

    def test_energy(self):
        r = run_example(data("fixtures", "coarse-only.json"), "--episodes", "400")
        self.assertEqual(r["mode"], "energy")
        self.check(r)

    def test_paper(self):
        r = run_example(data("fixtures", "coarse-only.json"), "--mode", "paper", "--episodes",
                        "200", "--max-steps", "300")
        self.assertEqual(r["mode"], "paper")
        self.check(r)


if __name__ == "__main__":
    unittest.main()
