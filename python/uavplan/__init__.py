"""uavplan: the hierarchical planner for cellular-connected UAVs, from Python.

Thin bindings over the C++ library (no second implementation): read a mission, plan it, write
the plan file byte for byte as ``uavplan plan`` does, verify and render it, and train agents on
the coarse MDP with the exact solver as the oracle. Full API: docs/python.md.

    import uavplan
    m = uavplan.read_mission("data/default.json")
    p = uavplan.plan(m, coarse="exact", coarse_only=True)
    print(p.feasible, p.summary.coarse_steps)
    open("plan.json", "w").write(uavplan.plan_to_json(p))
    assert uavplan.verify(m, p).ok

Errors in input raise uavplan.InputError (a ValueError) with the CLI's one-line message as
str(e) and its parts as e.file, e.pointer (a JSON pointer) and e.message.
"""

import random as _random

from ._core import (  # noqa: F401  (re-exported)
    InputError,
    Mission,
    Plan,
    PlanSummary,
    RouteStep,
    VerifyReport,
    Violation,
    Waypoint,
    __version__,
    parse_mission,
    plan,
    plan_from_json,
    plan_to_json,
    read_mission,
    read_plan,
    render,
    verify,
    write_plan,
)
from . import _core

__all__ = [
    "InputError", "Mission", "Plan", "PlanSummary", "RouteStep", "VerifyReport", "Violation",
    "Waypoint", "read_mission", "parse_mission", "plan", "plan_to_json", "plan_from_json",
    "read_plan", "write_plan", "verify", "render", "CoarseEnv", "Discrete", "MultiDiscrete",
    "ACTIONS",
]

#: Action names by index: the paper's moves, then the energy mode's recharge (when it exists).
ACTIONS = ("U", "D", "L", "R", "recharge")


class Discrete:
    """The actions {0, ..., n-1} (the attributes of gymnasium.spaces.Discrete that matter here)."""

    def __init__(self, n, seed=None):
        self.n = int(n)
        self.shape = ()
        self._rng = _random.Random(seed)

    def seed(self, seed=None):
        self._rng.seed(seed)

    def sample(self):
        return self._rng.randrange(self.n)

    def contains(self, x):
        return isinstance(x, int) and 0 <= x < self.n

    __contains__ = contains

    def __eq__(self, other):
        return isinstance(other, Discrete) and other.n == self.n

    def __repr__(self):
        return f"Discrete({self.n})"


class MultiDiscrete:
    """Observations (row, col, battery) with 0 <= x[i] < nvec[i] (as gymnasium's MultiDiscrete)."""

    def __init__(self, nvec, seed=None):
        self.nvec = tuple(int(v) for v in nvec)
        self.shape = (len(self.nvec),)
        self._rng = _random.Random(seed)

    def seed(self, seed=None):
        self._rng.seed(seed)

    def sample(self):
        return tuple(self._rng.randrange(v) for v in self.nvec)

    def contains(self, x):
        try:
            return len(x) == len(self.nvec) and all(0 <= int(v) < n for v, n in zip(x, self.nvec))
        except TypeError:
            return False

    __contains__ = contains

    def __eq__(self, other):
        return isinstance(other, MultiDiscrete) and other.nvec == self.nvec

    def __repr__(self):
        return f"MultiDiscrete({list(self.nvec)})"


class CoarseEnv(_core._CoarseEnv):
    """The coarse MDP of a mission, Gymnasium-style (no gymnasium import needed).

    CoarseEnv(mission, mode="energy"|"paper", max_episode_steps=None)

    The map is the one ``uavplan plan --coarse-only`` plans on, so its optimum is
    ``plan(mission, coarse="exact", coarse_only=True)``'s and ``optimal_action(obs)`` is the exact
    solver's action from any state.

    - observation: (row, col, battery quanta above min_battery), a tuple of ints;
      observation_space = MultiDiscrete((rows, cols, battery_levels)).
    - actions: 0..3 = U D L R, 4 = recharge (energy mode with recharge_s > 0 only);
      action_space = Discrete(num_actions).
    - reset(seed=None, options=None) -> (obs, info); step(action) -> (obs, reward, terminated,
      truncated, info); info["reached_destination"], info["crashed"], info["battery"], ...
    - rewards: energy: -seconds of the move, -empty_penalty_s for a crash (a move the battery
      cannot pay for, or an action the model masks); paper: Algorithm 1's (reward of the entered
      cell: power station +1, regular -0.1, destination +1000, no-fly -30).
    Transitions are deterministic; the seed only seeds the spaces' sample().
    """

    def __init__(self, mission, mode="energy", max_episode_steps=None):
        super().__init__(mission, mode, 0 if max_episode_steps is None else max_episode_steps)
        self.action_space = Discrete(self.num_actions)
        self.observation_space = MultiDiscrete((self.rows, self.cols, self.battery_levels))

    def reset(self, seed=None, options=None):
        """Back to the start with a full battery: (obs, info)."""
        if seed is not None:
            self.action_space.seed(seed)
            self.observation_space.seed(seed)
        obs = self._reset()
        return obs, self._info()

    def __repr__(self):
        return (f"<uavplan.CoarseEnv {self.mode} {self.rows}x{self.cols}, "
                f"{self.battery_levels} battery levels, {self.num_actions} actions>")
