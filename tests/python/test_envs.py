"""tactus.envs: registration, gymnasium's checker, determinism, rewards that are the engine's, and
clear errors for bad arguments."""
import json
import os
import subprocess
import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import tactus  # noqa: F401
import tactus.envs

NAMES = ("TactileScrape-v0", "TactileScrapeWeights-v0", "InHandPose-v0")


def rollout(env, seed, steps, action):
    obs, _ = env.reset(seed=seed)
    out = [obs]
    rewards = []
    for _ in range(steps):
        obs, reward, terminated, truncated, info = env.step(action)
        out.append(obs)
        rewards.append(reward)
        if terminated or truncated:
            break
    return out, rewards


def same(a, b):
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
    return np.array_equal(np.asarray(a), np.asarray(b))


def test_every_environment_is_registered_on_import_and_made_by_both_routes():
    for name in NAMES:
        assert "tactus/" + name in gymnasium.registry
    env = gymnasium.make("tactus/InHandPose-v0")
    assert isinstance(env.unwrapped, tactus.envs.InHandPoseEnv)
    env.close()
    env = tactus.envs.make("TactileScrape-v0")
    assert isinstance(env.unwrapped, tactus.envs.TactileScrapeEnv)
    env.close()


@pytest.mark.parametrize("name", NAMES)
def test_gymnasiums_checker_passes(name):
    env = tactus.envs.make(name).unwrapped
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env)
    messages = [str(w.message) for w in caught]
    if name != "TactileScrape-v0":
        # Their actions are in the problem's own units (the thesis's feedback weights; cm and
        # degrees of a pose estimate), not a box normalized to [-1, 1].
        messages = [m for m in messages if "symmetric and normalized" not in m]
    assert messages == []
    env.close()


def test_scrape_same_seed_same_episode_and_different_seeds_differ():
    env = tactus.envs.make("TactileScrape-v0", scene="scrape-elevated")
    action = np.array([0.2, -0.1, -0.3])
    a_obs, a_rew = rollout(env, 7, 60, action)
    b_obs, b_rew = rollout(env, 7, 60, action)
    c_obs, c_rew = rollout(env, 8, 60, action)
    assert len(a_obs) == 61
    assert all(same(x, y) for x, y in zip(a_obs, b_obs)) and a_rew == b_rew
    assert not np.array_equal(a_obs[-1]["pressure_kpa"], c_obs[-1]["pressure_kpa"])  # sensor noise differs
    assert a_rew != c_rew
    assert a_obs[-1]["pressure_kpa"].max() > 5.0  # by frame 60 the blade is pressed on the table


def test_scrape_with_zero_corrections_is_the_episode_learn_runs():
    """The per-frame rewards of TactileScrape-v0 add up to the EpisodeRunner episode reward that
    TactileScrapeWeights-v0 (and tactus-headless learn) gets for the same world seed."""
    theta = np.linspace(-1.0, 1.0, 18)
    scrape = tactus.envs.make("TactileScrape-v0", scene="scrape-ramp", feedback_weights=theta).unwrapped
    weights = tactus.envs.make("TactileScrapeWeights-v0", scene="scrape-ramp").unwrapped
    _, info = scrape.reset(seed=3)
    weights.reset(seed=3)
    total, steps, frames, done = 0.0, 0, 0, False
    while not done:
        obs, reward, done, truncated, step_info = scrape.step(np.zeros(3))
        assert not truncated
        total += reward
        steps += 1
        frames += step_info["frames"]
    _, episode_reward, terminated, _, w_info = weights.step(theta)
    assert terminated and w_info["engine_seed"] == info["engine_seed"]
    assert w_info["status"] == step_info["status"] == "ok"
    assert frames == w_info["frames"] and steps in (frames, frames + 1)  # the last step may end between frames
    assert episode_reward < -1.0
    assert total == pytest.approx(episode_reward, rel=1e-9)
    assert step_info["episode_reward"] == episode_reward  # the same sum, bit for bit
    # Phases run in order over the episode and the canonical phase falls from 1.
    assert obs["phase"][0] < 0.1


def test_scrape_reset_options_choose_scene_and_skill():
    env = tactus.envs.make("TactileScrape-v0").unwrapped
    _, info = env.reset(seed=1)
    assert info["scene"] == "scrape-elevated"
    _, info = env.reset(seed=1, options={"scene": "scrape"})
    assert info["scene"] == "scrape"
    with pytest.raises(ValueError, match="unknown reset option"):
        env.reset(options={"sceen": "scrape"})
    with pytest.raises(ValueError, match="known"):
        env.reset(options={"scene": "no-such-scene"})
    with pytest.raises(ValueError, match="neither a file nor a shipped skill"):
        env.reset(options={"skill": "no-such-skill"})


def test_a_lifted_target_is_felt_as_a_worse_reward():
    env = tactus.envs.make("TactileScrape-v0", scene="scrape").unwrapped
    _, plain = rollout(env, 2, 400, np.zeros(3))
    _, lifted = rollout(env, 2, 400, np.array([0.0, 0.0, 1.0]))  # +2 cm: the blade never touches
    assert sum(lifted) < sum(plain) - 1.0


def test_weights_env_same_seed_same_reward_different_seeds_differ():
    env = tactus.envs.make("TactileScrapeWeights-v0").unwrapped
    theta = np.full(18, 0.5)
    r = []
    for seed in (4, 4, 5):
        env.reset(seed=seed)
        r.append(env.step(theta)[1])
    assert r[0] == r[1] and r[0] != r[2]


def test_inhand_pose_reward_is_minus_the_weighted_pose_error():
    env = tactus.envs.make("InHandPose-v0", objects=["hammer"]).unwrapped
    env.reset(seed=11)
    x, y, a = env._trial.true_pose
    assert env.step([x, y, a])[1] == pytest.approx(0.0, abs=1e-12)
    env.reset(seed=11)
    assert env.step([x + 3.0, y + 4.0, a])[1] == pytest.approx(-5.0)
    env.reset(seed=11)
    _, reward, _, _, info = env.step([x, y, a - 12.0])
    assert info["angle_error_deg"] == pytest.approx(12.0)
    assert reward == pytest.approx(-12.0 / 6.0)
    # The tape looks the same turned by half a turn: an estimate 180 degrees off is exact.
    tape = tactus.envs.make("InHandPose-v0", objects=["tape"], deg_per_cm=10.0).unwrapped
    tape.reset(seed=2)
    x, y, a = tape._trial.true_pose
    assert tape.step([x, y, a + 180.0])[1] == pytest.approx(0.0, abs=1e-9)


def test_inhand_pose_is_grasp_zero_of_the_cli_dataset_with_the_same_seed(tmp_path):
    cli = os.environ.get("TACTUS_HEADLESS_BIN")
    if not cli:
        pytest.skip("TACTUS_HEADLESS_BIN is not set (ctest sets it)")
    env = tactus.envs.make("InHandPose-v0", objects=["screwdriver"]).unwrapped
    obs, info = env.reset(seed=5)
    out = tmp_path / "grasps.jsonl"
    subprocess.run([cli, "grasps", "--object", "screwdriver", "--count", "1", "--seed", str(info["engine_seed"]),
                    "--out", str(out)], check=True, capture_output=True)
    grasp = json.loads(out.read_text().splitlines()[1])
    expected = np.array(grasp["frames"][0]["pressure_kpa"], dtype=np.float64).reshape(obs["pressure_kpa"].shape)
    np.testing.assert_allclose(obs["pressure_kpa"], expected.astype(np.float32), rtol=1e-6, atol=1e-6)
    assert expected.max() > 2.0
    truth = env._trial.true_pose
    assert truth == pytest.approx((grasp["true_pose"]["x_cm"], grasp["true_pose"]["y_cm"], grasp["true_pose"]["angle_deg"]),
                                  abs=1e-6)


def test_inhand_pose_same_seed_same_grasp_different_seeds_differ():
    env = tactus.envs.make("InHandPose-v0").unwrapped
    a, ia = env.reset(seed=3)
    b, ib = env.reset(seed=3)
    c, ic = env.reset(seed=4)
    assert same(a, b) and ia == ib
    assert not same(a, c)


def test_rgb_array_render_is_the_studio_view():
    env = tactus.envs.make("TactileScrape-v0", render_mode="rgb_array", render_width=96, render_height=64).unwrapped
    env.reset(seed=1)
    for _ in range(5):
        env.step(np.zeros(3))
    image = env.render()
    assert image.shape == (64, 96, 3) and image.dtype == np.uint8
    assert image.std() > 5.0  # a scene, not a blank frame
    inhand = tactus.envs.make("InHandPose-v0", render_mode="rgb_array", render_width=32, render_height=32).unwrapped
    inhand.reset(seed=1)
    assert inhand.render().shape == (32, 32, 3)
    assert tactus.envs.make("InHandPose-v0").unwrapped.render() is None  # no render_mode: nothing drawn


def test_bad_arguments_raise_value_or_type_errors():
    with pytest.raises(ValueError, match="unknown environment"):
        tactus.envs.make("Nope-v0")
    with pytest.raises(ValueError, match="render_mode"):
        tactus.envs.TactileScrapeEnv(render_mode="ansi")
    with pytest.raises(ValueError, match="max_correction_m"):
        tactus.envs.make("TactileScrape-v0", max_correction_m=5.0)
    with pytest.raises(TypeError, match="max_correction_m"):
        tactus.envs.make("TactileScrape-v0", max_correction_m="big")
    with pytest.raises(ValueError, match="feedback_weights"):
        tactus.envs.make("TactileScrape-v0", feedback_weights=np.zeros(5))
    with pytest.raises(ValueError, match="scrape-elevated"):  # the message lists the known scenes
        tactus.envs.make("TactileScrape-v0", scene="no-such-scene")
    with pytest.raises(TypeError, match="scene"):
        tactus.envs.make("TactileScrape-v0", scene=3)
    with pytest.raises(ValueError, match="known"):
        tactus.envs.make("InHandPose-v0", objects=["anvil"]).reset(seed=0)
    env = tactus.envs.make("TactileScrape-v0").unwrapped
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"shape \(3,\)"):
        env.step(np.zeros(4))
    with pytest.raises(ValueError, match="finite"):
        env.step([0.0, np.nan, 0.0])
    with pytest.raises(TypeError):
        env.step(["a", "b", "c"])
    weights = tactus.envs.make("TactileScrapeWeights-v0").unwrapped
    weights.reset(seed=0)
    with pytest.raises(ValueError, match=r"shape \(18,\)"):
        weights.step(np.zeros(17))
