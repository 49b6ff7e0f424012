"""uavplan's Python API: missions, plans, errors, verify, render, plan files."""

import json
import os
import tempfile
import unittest

import uavplan
from support import SMALL_MISSION, TestCase, data, run_cli


class MissionTest(TestCase):
    def test_read_mission_fields(self):
        m = uavplan.read_mission(data("default.json"))
        self.assertEqual((m.rows, m.cols, m.cell_m), (20, 20, 800))
        self.assertEqual(m.start, (1, 1))
        self.assertEqual(m.destination, (14, 14))
        self.assertIn((2, 2), m.power_stations)
        self.assertEqual(m.seed, 1)
        self.assertEqual(str(m.source), data("default.json"))

    def test_input_error_is_the_cli_message_with_its_pointer(self):
        with open(data("default.json"), encoding="utf-8") as f:
            doc = json.load(f)
        doc["base_stations"][0]["tx_power_dbm"] = "abc"
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "bad.json")
            with open(bad, "w", encoding="utf-8") as f:
                json.dump(doc, f)
            code, _, err = run_cli("validate", bad)
            self.assertEqual(code, 2)
            with self.assertRaises(uavplan.InputError) as ctx:
                uavplan.read_mission(bad)
        e = ctx.exception
        self.assertIsInstance(e, ValueError)
        self.assertEqual(str(e), err.strip())  # the one line the CLI prints
        self.assertEqual(e.pointer, "/base_stations/0/tx_power_dbm")
        self.assertEqual(e.file, bad)
        self.assertIn("expected", e.message)

    def test_missing_file(self):
        with self.assertRaises(uavplan.InputError) as ctx:
            uavplan.read_mission("/nonexistent/mission.json")
        self.assertEqual(ctx.exception.file, "/nonexistent/mission.json")

    def test_bad_method_names(self):
        m = uavplan.read_mission(SMALL_MISSION)
        with self.assertRaisesRegex(uavplan.InputError, 'expected paper, energy or exact, got "fast"'):
            uavplan.plan(m, coarse="fast")
        with self.assertRaisesRegex(uavplan.InputError, 'expected q or exact, got "x"'):
            uavplan.plan(m, fine="x")


class PlanTest(TestCase):
    @classmethod
    def setUpClass(cls):
        cls.mission = uavplan.read_mission(SMALL_MISSION)
        cls.plan = uavplan.plan(cls.mission)

    def test_fields_mirror_the_plan_file(self):
        p = self.plan
        doc = json.loads(uavplan.plan_to_json(p))
        self.assertTrue(p.feasible)
        self.assertIsNone(p.reason)
        self.assertEqual(p.mission, doc["mission"])
        self.assertEqual(p.coarse.method, doc["coarse"]["method"])
        self.assertEqual(p.coarse.policy, doc["coarse"]["policy"])
        self.assertEqual([list(s.cell) for s in p.coarse.route],
                         [s["cell"] for s in doc["coarse"]["route"]])
        for key in ("time_s", "distance_m", "energy", "min_battery", "recharges", "coarse_steps"):
            self.assertEqual(getattr(p.summary, key), doc["summary"][key], key)
        self.assertEqual(p.fine.method, doc["fine"]["method"])
        self.assertEqual(p.seed, doc["seed"])

    def test_trajectory_array(self):
        import numpy as np
        t = self.plan.trajectory
        doc = json.loads(uavplan.plan_to_json(self.plan))["trajectory"]
        self.assertIsInstance(t, np.ndarray)
        self.assertEqual(t.shape, (len(doc), 5))
        for row, w in zip(t, doc):
            self.assertEqual(list(row), [w["t_s"], *w["position_m"], w["battery"]])
        self.assertTrue(np.all(np.diff(t[:, 0]) >= 0))
        self.assertEqual(self.plan.events[0], "takeoff")
        self.assertEqual(self.plan.events[-1], "land")
        self.assertEqual([w.event for w in self.plan.waypoints], self.plan.events)

    def test_trajectory_without_numpy_is_a_list_of_tuples(self):
        from unittest import mock
        with mock.patch.dict("sys.modules", {"numpy": None}):  # `import numpy` now fails
            t = self.plan.trajectory
        self.assertIsInstance(t, list)
        w = self.plan.waypoints
        self.assertEqual(t, [(x.t_s, *x.position_m, x.battery) for x in w])

    def test_coarse_only_has_no_trajectory(self):
        p = uavplan.plan(self.mission, coarse_only=True)
        self.assertEqual(len(p.trajectory), 0)
        self.assertTrue(p.coarse_only)
        self.assertNotIn("trajectory", json.loads(uavplan.plan_to_json(p)))

    def test_infeasible_plan_has_a_reason(self):
        m = uavplan.parse_mission(
            json.dumps({"grid": {"rows": 3, "cols": 3, "cell_m": 800}, "start": [0, 0],
                        "destination": [2, 2], "uav": {"endurance_s": 120}}), "short.json")
        p = uavplan.plan(m, coarse="exact", coarse_only=True)
        self.assertFalse(p.feasible)
        self.assertIn("battery", p.reason)

    def test_plan_file_round_trip(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "plan.json")
            uavplan.write_plan(self.plan, path)
            self.assertEqual(uavplan.read_plan(path), self.plan)
            with open(path, encoding="utf-8") as f:
                self.assertEqual(f.read(), uavplan.plan_to_json(self.plan))
        self.assertEqual(uavplan.plan_from_json(uavplan.plan_to_json(self.plan)), self.plan)

    def test_unwritable_plan_file_is_an_os_error(self):
        with self.assertRaises(OSError) as ctx:
            uavplan.write_plan(self.plan, "/nonexistent-folder/plan.json")
        self.assertIn("/nonexistent-folder/plan.json", str(ctx.exception))

    def test_plan_file_errors_carry_the_pointer(self):
        text = uavplan.plan_to_json(self.plan).replace('"feasible": true', '"feasible": 3')
        with self.assertRaises(uavplan.InputError) as ctx:
            uavplan.plan_from_json(text, "p.json")
        self.assertEqual(ctx.exception.pointer, "/feasible")
        self.assertTrue(str(ctx.exception).startswith("p.json: /feasible: "))


class VerifyTest(TestCase):
    def test_report_matches_the_cli(self):
        m = uavplan.read_mission(SMALL_MISSION)
        p = uavplan.plan(m)
        report = uavplan.verify(m, p)
        self.assertTrue(report.ok)
        self.assertTrue(report)
        self.assertEqual(report.violations, [])
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "plan.json")
            uavplan.write_plan(p, path)
            code, out, _ = run_cli("verify", SMALL_MISSION, path)
        self.assertEqual(code, 0)
        self.assertEqual(str(report), out.decode())

    def test_a_tampered_plan_fails(self):
        m = uavplan.read_mission(data("fixtures", "coarse-only.json"))
        p = uavplan.plan(m, coarse="exact", coarse_only=True)
        doc = json.loads(uavplan.plan_to_json(p))
        doc["coarse"]["route"][3]["battery"] += 0.05
        bad = uavplan.plan_from_json(json.dumps(doc))
        report = uavplan.verify(m, bad)
        self.assertFalse(report.ok)
        kinds = {v.kind for v in report.violations}
        self.assertIn("route_battery", kinds)
        v = next(v for v in report.violations if v.kind == "route_battery")
        self.assertEqual(v.route_index, 3)
        self.assertIn("verify: ", str(report))


class RenderTest(TestCase):
    def test_render_writes_pngs(self):
        m = uavplan.read_mission(SMALL_MISSION)
        p = uavplan.plan(m)
        with tempfile.TemporaryDirectory() as d:
            files = uavplan.render(m, p, os.path.join(d, "img"), width_px=320, height_px=240)
            names = [os.path.basename(str(f)) for f in files]
            self.assertEqual(names[:4], ["3d_overview.png", "3d_top.png", "policy.png",
                                         "battery.png"])
            for f in files:
                with open(f, "rb") as fh:
                    self.assertEqual(fh.read(8), b"\x89PNG\r\n\x1a\n")


if __name__ == "__main__":
    unittest.main()
