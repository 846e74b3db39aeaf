"""smart.envs.VergenceEnv: the Gymnasium contract, determinism, and a reward that means vergence."""
import numpy as np
import pytest

import smart
from smart.envs import AttentionEnv, VergenceEnv, check_env


@pytest.fixture(scope="module")
def env(table_top):
    return VergenceEnv(table_top, max_steps=50)


def test_passes_the_environment_checker(env):
    check_env(env, seed=3, steps=5)


def test_spaces_describe_what_reset_and_step_return(env):
    obs, info = env.reset(seed=1)
    assert set(obs) == {"left", "right", "joints"}
    assert obs["left"].shape == (240, 320, 3) and obs["left"].dtype == np.uint8
    assert obs["joints"].dtype == np.float32 and obs["joints"].shape == (8,)
    assert env.action_space.shape == (4,)
    assert np.isfinite(info["disparity_px"])
    assert env.render().shape == (240, 640, 3)


def test_different_seeds_start_from_different_poses(env):
    a, _ = env.reset(seed=1)
    b, _ = env.reset(seed=2)
    assert not np.array_equal(a["joints"], b["joints"])


def test_turning_the_right_eye_against_the_disparity_raises_the_reward(env):
    # A proportional vergence policy on the reward's own signal: the disparity shrinks to a
    # pixel or two and the reward rises towards 0.
    _, info = env.reset(seed=5)
    start = abs(info["disparity_px"])
    fx = env.head.render()["right"]["camera"]["fx"]
    reward = None
    for _ in range(40):
        velocity = np.zeros(4, np.float32)
        velocity[3] = np.clip(-0.5 * np.arctan(info["disparity_px"] / fx) / 0.02, -3, 3)
        _, reward, terminated, truncated, info = env.step(velocity)
        assert not terminated
    assert start > 5
    assert abs(info["disparity_px"]) < 2.0
    assert reward == pytest.approx(-abs(info["disparity_px"]))


def test_truncates_after_max_steps(table_top):
    short = VergenceEnv(table_top, max_steps=3)
    short.reset(seed=0)
    flags = [short.step(np.zeros(4, np.float32))[3] for _ in range(3)]
    assert flags == [False, False, True]


def test_position_actions_and_bad_arguments(table_top, env):
    positional = VergenceEnv(table_top, action_mode="position", max_steps=5)
    positional.reset(seed=0)
    target = np.array([0.1, 0.0, 0.05, 0.0], np.float32)
    for _ in range(5):
        obs, *_ = positional.step(target)
    assert np.allclose(obs["joints"][:4], target, atol=0.02)
    with pytest.raises(ValueError, match="action_mode"):
        VergenceEnv(table_top, action_mode="torque")
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(2))
    with pytest.raises(ValueError, match="finite"):
        env.step(np.array([0, 0, np.inf, 0]))


def test_attention_env_rewards_a_fixation_on_a_new_object_once(table_top):
    # Where the closed loop fixated its first object: both eyes on it, converged.
    fixation = next(e for e in smart.ClosedLoop(table_top).run(1)["events"]
                    if e["event"] == "fixation")
    joints = np.array([fixation["joints"][name] for name in smart.joint_names], np.float32)
    env = AttentionEnv(table_top, action_mode="position", max_steps=40)
    check_env(env, seed=2, steps=3)
    obs, info = env.reset(seed=0)
    assert info["fixated"] == []
    rewards, objects = [], []
    for _ in range(30):  # slew there (at most 8 rad/s for the eyes, 3 for the neck), then stay
        obs, reward, terminated, truncated, info = env.step(joints)
        rewards.append(reward)
        objects.append(info["object"])
    assert sum(rewards) == 1.0  # rewarded once, on arriving
    assert info["fixated"] == [fixation["gt"]["object"]] == [objects[-1]]
    assert not terminated
    with pytest.raises(ValueError, match="fixation_disparity_deg"):
        AttentionEnv(table_top, fixation_disparity_deg=0)
