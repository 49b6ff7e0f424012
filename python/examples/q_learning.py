#!/usr/bin/env python3
"""Tabular Q-learning in Python on uavplan.CoarseEnv, scored against the exact oracle.

    PYTHONPATH=build/python python3 python/examples/q_learning.py data/default.json
    PYTHONPATH=build/python python3 python/examples/q_learning.py data/default.json --mode paper

The agent knows nothing but the environment's (obs, reward, terminated, truncated, info): no
action masks, no map. It learns with epsilon-greedy one-step Q-learning (Sutton & Barto 6.5)
and a table indexed by the observation (row, col, battery) in energy mode, by the cell alone in
paper mode (Algorithm 1's state). Afterwards its greedy policy is rolled out once and compared
with an episode driven by env.optimal_action (the exact solver on the same map): moves, mission
time (energy mode: minus the return), and on how many of the oracle's states the greedy action
is the oracle's (ties: another action can be optimal too).
"""

import argparse
import random
import sys

import uavplan


def greedy(q_row):
    """Index of the largest value, lowest index on ties."""
    best = 0
    for a in range(1, len(q_row)):
        if q_row[a] > q_row[best]:
            best = a
    return best


def train(env, key, episodes, alpha, gamma, epsilon0, seed):
    rng = random.Random(seed)
    n = env.action_space.n
    q = {}
    reached = 0
    for episode in range(episodes):
        # Epsilon falls linearly to 1 % over the first 80 % of the episodes.
        epsilon = max(0.01, epsilon0 * (1.0 - episode / (0.8 * episodes)))
        obs, _ = env.reset(seed=seed + episode)
        while True:
            row = q.setdefault(key(obs), [0.0] * n)
            a = rng.randrange(n) if rng.random() < epsilon else greedy(row)
            obs1, r, terminated, truncated, info = env.step(a)
            target = r if terminated else r + gamma * max(q.setdefault(key(obs1), [0.0] * n))
            row[a] += alpha * (target - row[a])
            obs = obs1
            if terminated or truncated:
                reached += info["reached_destination"]
                break
    return q, reached


def rollout(env, choose):
    """One episode with choose(obs) -> action: (moves, return, time_s, reached, states)."""
    obs, _ = env.reset()
    moves, total, states = 0, 0.0, []
    seen = set()
    while True:
        states.append(obs)
        a = choose(obs)
        if a is None or (obs, a) in seen:  # no action, or a greedy loop
            return moves, total, False, states
        seen.add((obs, a))
        obs, r, terminated, truncated, info = env.step(a)
        total += r
        moves += a != 4
        if terminated or truncated:
            return moves, total, info["reached_destination"], states


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mission")
    ap.add_argument("--mode", choices=("energy", "paper"), default="energy")
    ap.add_argument("--episodes", type=int, default=5000)
    ap.add_argument("--alpha", type=float, default=0.5)
    ap.add_argument("--gamma", type=float, default=None,
                    help="discount (default 1.0 in energy mode: minimum time; 0.9 in paper "
                         "mode, Algorithm 1's)")
    ap.add_argument("--epsilon", type=float, default=0.05)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--max-steps", type=int, default=None,
                    help="episode cap (default: the environment's, 4 x states or 10 000)")
    args = ap.parse_args(argv)
    gamma = args.gamma if args.gamma is not None else (1.0 if args.mode == "energy" else 0.9)

    mission = uavplan.read_mission(args.mission)
    env = uavplan.CoarseEnv(mission, mode=args.mode, max_episode_steps=args.max_steps)
    key = (lambda o: o[:2]) if args.mode == "paper" else (lambda o: o)
    print(f"{mission.name}: {env!r}, action space {env.action_space}, "
          f"observation space {env.observation_space}")

    q, reached = train(env, key, args.episodes, args.alpha, gamma, args.epsilon, args.seed)
    print(f"trained {args.episodes} episodes (alpha {args.alpha}, gamma {gamma}, "
          f"epsilon {args.epsilon} -> 0.01): {reached} reached the destination, "
          f"{len(q)} table rows")

    n = env.action_space.n
    learned = rollout(env, lambda o: greedy(q[key(o)]) if key(o) in q else None)
    oracle = rollout(env, env.optimal_action)
    agree = sum(1 for o in oracle[3] if key(o) in q and env.optimal_action(o) is not None
                and greedy(q[key(o)]) == env.optimal_action(o))
    decisions = sum(1 for o in oracle[3] if env.optimal_action(o) is not None)

    def describe(name, r):
        moves, total, ok, _ = r
        time = f", time {-total:.1f} s" if args.mode == "energy" else ""
        return (f"{name}: {'reached' if ok else 'did NOT reach'} the destination in {moves} "
                f"moves, return {total:.1f}{time}")

    print(describe("oracle ", oracle))
    print(describe("learned", learned))
    if learned[2]:
        gap = learned[0] - oracle[0]
        line = f"gap to oracle: {gap} moves ({100.0 * gap / oracle[0]:.1f} %)"
        if args.mode == "energy":
            line += f", {oracle[1] - learned[1]:.1f} s"
        print(line)
    else:
        print("gap to oracle: the learned policy does not reach the destination")
    print(f"greedy action = the oracle's on {agree}/{decisions} of the oracle's states")
    # One machine-readable line (python/tests/test_example.py reads it).
    print(f"result mode={args.mode} reached={int(learned[2])} learned_moves={learned[0]} "
          f"oracle_moves={oracle[0]} learned_return={learned[1]:.6f} "
          f"oracle_return={oracle[1]:.6f} agree={agree} decisions={decisions} actions={n}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
