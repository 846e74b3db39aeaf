#!/usr/bin/env python3
"""A random-policy rollout of smart.envs.VergenceEnv, beside a proportional vergence policy.

    PYTHONPATH=build/release/python python3 examples/python/vergence_env_random_policy.py [--out F.png]

The reward is minus the absolute disparity at the fovea (pixels): random eye movements leave it
far from 0, turning the right eye against the disparity brings it to 0.
"""
import argparse

import matplotlib.pyplot as plt
import numpy as np

from smart.envs import VergenceEnv


def rollout(env, policy, seed, steps):
    obs, info = env.reset(seed=seed)
    rewards = []
    for _ in range(steps):
        obs, reward, terminated, truncated, info = env.step(policy(obs, info))
        rewards.append(reward)
        if terminated or truncated:
            break
    return rewards


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=100)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", help="write the figure to this PNG instead of showing it")
    args = parser.parse_args()

    env = VergenceEnv(max_steps=args.steps)
    env.action_space.seed(args.seed)
    random_policy = lambda obs, info: env.action_space.sample() * np.array([0, 0, 0.2, 0.2],
                                                                           np.float32)
    fx = env.head.render()["right"]["camera"]["fx"]

    def proportional(obs, info):
        action = np.zeros(4, np.float32)
        if np.isfinite(info["disparity_px"]):  # turn the right eye by half the disparity
            action[3] = np.clip(-0.5 * np.arctan(info["disparity_px"] / fx) / 0.02, -3, 3)
        return action

    random_rewards = rollout(env, random_policy, args.seed, args.steps)
    verging_rewards = rollout(env, proportional, args.seed, args.steps)
    print(f"mean reward: random {np.mean(random_rewards):.1f}, "
          f"proportional {np.mean(verging_rewards):.1f} (pixels of disparity, negated)")

    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(random_rewards, label="random eye velocities")
    ax.plot(verging_rewards, label="proportional vergence")
    ax.set_xlabel("step (20 ms)")
    ax.set_ylabel("reward: -|disparity| (px)")
    ax.legend()
    fig.tight_layout()
    if args.out:
        fig.savefig(args.out, dpi=80)
        print("wrote", args.out)
    else:
        plt.show()


if __name__ == "__main__":
    main()
