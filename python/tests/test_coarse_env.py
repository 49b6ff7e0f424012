"""uavplan.CoarseEnv: spaces, rewards, crashes, truncation, and the exact oracle."""

import json
import math
import unittest

import uavplan
from support import TestCase, data, mission_text

# data/ missions, plus one whose optimum is not the Manhattan distance: with half the battery
# kept in reserve, coarse-only.json's exact route takes 28 moves instead of 26.
MISSIONS = [(data("default.json"), {}), (data("fig4.json"), {}),
            (data("fixtures", "coarse-only.json"), {}),
            (data("fixtures", "coarse-only.json"), {"min_battery": 0.5})]


def oracle_episode(env):
    """Follows optimal_action from the start: (moves, recharges, return, last info)."""
    obs, info = env.reset()
    moves = recharges = 0
    total = 0.0
    while True:
        a = env.optimal_action(obs)
        if a is None:
            raise AssertionError(f"no optimal action at {obs}")
        obs, r, terminated, truncated, info = env.step(a)
        total += r
        if a == 4:
            recharges += 1
        else:
            moves += 1
        if terminated or truncated:
            return moves, recharges, total, info


class OracleTest(TestCase):
    def test_oracle_episode_takes_the_exact_optimum_number_of_moves(self):
        for path, uav in MISSIONS:
            m = uavplan.parse_mission(mission_text(path, **uav), path)
            best = uavplan.plan(m, coarse="exact", coarse_only=True)
            if not best.feasible:  # fig4.json: no power station but the start in range
                for mode in ("energy", "paper"):
                    env = uavplan.CoarseEnv(m, mode=mode)
                    self.assertIsNone(env.optimal_action(env.reset()[0]), path)
                continue
            for mode in ("energy", "paper"):
                with self.subTest(mission=path, uav=uav, mode=mode):
                    env = uavplan.CoarseEnv(m, mode=mode)
                    moves, recharges, total, info = oracle_episode(env)
                    self.assertTrue(info["reached_destination"])
                    self.assertFalse(info["crashed"])
                    self.assertEqual(moves, best.summary.coarse_steps)
                    if mode == "energy":
                        # Rewards are -seconds: the return is minus the optimal mission time.
                        self.assertAlmostEqual(total, -best.summary.time_s, delta=1e-9 * total)
                    else:
                        self.assertFalse(info["battery_depleted"])

    def test_oracle_with_recharge_time_uses_the_recharge_action(self):
        m = uavplan.parse_mission(mission_text(data("default.json"), recharge_s=120),
                                  data("default.json"))
        best = uavplan.plan(m, coarse="exact", coarse_only=True)
        env = uavplan.CoarseEnv(m)
        self.assertEqual(env.action_space.n, 5)
        moves, recharges, total, info = oracle_episode(env)
        self.assertTrue(info["reached_destination"])
        self.assertEqual(moves, best.summary.coarse_steps)
        self.assertEqual(recharges, best.summary.recharges)
        self.assertGreater(recharges, 0)
        self.assertAlmostEqual(total, -best.summary.time_s, delta=1e-9 * abs(total))

    def test_no_optimal_action_where_no_route_exists(self):
        m = uavplan.parse_mission(SHORT_RANGE, "short.json")
        env = uavplan.CoarseEnv(m)
        obs, _ = env.reset()
        self.assertIsNone(env.optimal_action(obs))
        self.assertIsNone(env.optimal_action((2, 2, 0)))  # the destination itself
        with self.assertRaises(ValueError):
            env.optimal_action((3, 0, 0))  # outside the grid


# 3 x 3 cells, no power station but the start, two moves a charge: the destination is 4 moves.
SHORT_RANGE = json.dumps({
    "name": "short", "grid": {"rows": 3, "cols": 3, "cell_m": 800},
    "uav": {"speed_mps": 800 / 60, "endurance_s": 120}, "start": [0, 0], "destination": [2, 2],
    "power_stations": [], "no_fly_cells": [[1, 1]]})


class SpacesAndStepsTest(TestCase):
    def test_spaces(self):
        m = uavplan.read_mission(data("default.json"))
        env = uavplan.CoarseEnv(m)
        # 800 m cells at 13.333333333333334 m/s for 600 s: 0.1 of a battery a move, 10 quanta.
        self.assertEqual(env.action_space, uavplan.Discrete(4))
        self.assertEqual(env.observation_space.nvec, (20, 20, 11))
        self.assertAlmostEqual(env.quantum, 0.1, places=12)
        obs, info = env.reset(seed=3)
        self.assertEqual(obs, (1, 1, 10))
        self.assertIn(obs, env.observation_space)
        self.assertEqual(info["battery"], 1.0)
        draws = [env.action_space.sample() for _ in range(20)]
        env.reset(seed=3)
        self.assertEqual(draws, [env.action_space.sample() for _ in range(20)])

    def test_energy_rewards_crash_and_invalid_actions(self):
        env = uavplan.CoarseEnv(uavplan.parse_mission(SHORT_RANGE, "short.json"))
        self.assertEqual(env.observation_space.nvec, (3, 3, 3))
        obs, _ = env.reset()
        self.assertEqual(env.action_mask(obs), [False, True, False, True])  # U D L R at [0, 0]
        obs, r, term, trunc, info = env.step(3)  # R
        self.assertEqual((obs, term, trunc), ((0, 1, 1), False, False))
        self.assertAlmostEqual(r, -60.0)
        self.assertAlmostEqual(info["battery"], 0.5)
        obs, r, term, _, _ = env.step(3)  # R: the battery is now empty
        self.assertEqual(obs, (0, 2, 0))
        obs, r, term, trunc, info = env.step(1)  # D needs a quantum that is not there
        self.assertTrue(term and info["crashed"] and not info["invalid_action"])
        self.assertFalse(info["reached_destination"])
        self.assertEqual(r, -env.empty_penalty_s)
        with self.assertRaises(RuntimeError):
            env.step(0)  # the episode is over
        env.reset()
        _, r, term, _, info = env.step(0)  # U leaves the grid: masked, so a crash
        self.assertTrue(term and info["crashed"] and info["invalid_action"])
        self.assertEqual(r, -env.empty_penalty_s)
        env.reset()
        with self.assertRaises(ValueError):
            env.step(4)  # no recharge action without recharge_s

    def test_paper_rewards_and_battery_accounting(self):
        env = uavplan.CoarseEnv(uavplan.parse_mission(SHORT_RANGE, "short.json"), mode="paper")
        self.assertEqual(env.action_space.n, 4)
        obs, _ = env.reset()
        obs, r, term, _, info = env.step(0)  # U off the grid: stay, the start's reward (+1)
        self.assertEqual((obs, r, term), ((0, 0, 2), 1.0, False))
        _, r, _, _, _ = env.step(1)  # D to a regular cell
        self.assertAlmostEqual(r, -0.1)
        _, r, _, _, info = env.step(3)  # R into the no-fly cell [1, 1]: allowed, penalised
        self.assertEqual(r, -30.0)
        self.assertFalse(info["battery_depleted"])
        obs, r, term, _, info = env.step(3)  # R: a third move on two quanta
        self.assertEqual(obs, (1, 2, 0))
        self.assertTrue(info["battery_depleted"])
        self.assertFalse(term)
        obs, r, term, _, info = env.step(1)  # D reaches the destination
        self.assertEqual((r, term, info["reached_destination"]), (1000.0, True, True))

    def test_truncation(self):
        env = uavplan.CoarseEnv(uavplan.read_mission(data("default.json")), max_episode_steps=3)
        env.reset()
        results = [env.step(a) for a in (1, 0, 1)]  # D U D
        self.assertEqual([r[3] for r in results], [False, False, True])
        self.assertEqual([r[2] for r in results], [False, False, False])
        self.assertEqual(results[-1][4]["steps"], 3)

    def test_bad_mode(self):
        with self.assertRaises(ValueError):
            uavplan.CoarseEnv(uavplan.read_mission(data("fig4.json")), mode="fast")

    def test_map_is_the_coarse_only_one(self):
        # Cells without any covered voxel are no-fly for --coarse-only, and so for the env.
        m = uavplan.read_mission(data("default.json"))
        env = uavplan.CoarseEnv(m)
        rows = env.ascii_map()
        self.assertEqual(len(rows), 20)
        for r, c in m.no_fly_cells:
            self.assertEqual(rows[r][c], "X")
        self.assertEqual(rows[1][1], "S")
        self.assertEqual(rows[14][14], "D")


if __name__ == "__main__":
    unittest.main()
