"""tactus.dmp, tactus.reps and tactus.tactile against the CLI: same numbers for the same inputs and
seeds, the same file bytes, and the CLI's messages for bad arguments."""
import json

import numpy as np
import pytest

import tactus
from conftest import cli_error, cli_json, run_cli


def _write_demo(path, shift=0.0):
    t = np.linspace(0.0, 1.2, 121) + 0.3  # need not start at 0
    s = (t - t[0]) / 1.2
    x = 0.4 * (10 * s**3 - 15 * s**4 + 6 * s**5) + shift  # minimum jerk from 0 to 0.4
    y = 0.05 * np.sin(np.pi * s)                          # out and back (no goal scaling)
    with open(path, "w") as f:
        f.write("t,x,y\n")
        for row in zip(t, x, y):
            f.write(",".join(repr(float(v)) for v in row) + "\n")
    return np.column_stack([t, x, y])


def test_dmp_fit_and_rollout_equal_cli(tmp_path):
    demo = _write_demo(tmp_path / "demo.csv")
    model = tmp_path / "model.json"
    cli_json("dmp", "fit", "--demo", tmp_path / "demo.csv", "--kernels", 20, "--out", model)
    d = tactus.dmp.fit([demo], kernels=20)
    assert json.loads(d.to_json()) == json.loads(model.read_text())["dmp"]
    # The model file written from Python is the CLI's, byte for byte.
    columns, loaded = tactus.dmp.load_model(model)
    assert columns == ["x", "y"]
    tactus.dmp.save_model(tmp_path / "py_model.json", d, columns)
    assert (tmp_path / "py_model.json").read_bytes() == model.read_bytes()

    cli_out = tmp_path / "rollout.csv"
    r = cli_json("dmp", "rollout", "--model", model, "--goal", "0.5,0.01", "--tau", 0.9, "--dt", 0.002,
                 "--derivatives", "--out", cli_out)
    traj = loaded.rollout(goal=[0.5, 0.01], tau=0.9, dt=0.002)
    table = np.loadtxt(cli_out, delimiter=",", skiprows=1)
    np.testing.assert_array_equal(table[:, 0], traj["t"])
    np.testing.assert_array_equal(table[:, 1:3], traj["positions"])
    assert traj["positions"][-1].tolist() == [r["final"]["x"], r["final"]["y"]]
    assert abs(traj["positions"][-1, 0] - 0.5) < 0.01  # it reaches the new goal
    tactus.dmp.write_trajectory_csv(tmp_path / "py_rollout.csv", columns, traj, derivatives=True)
    assert (tmp_path / "py_rollout.csv").read_bytes() == cli_out.read_bytes()


def test_dmp_bad_arguments(tmp_path):
    demo = _write_demo(tmp_path / "demo.csv")
    d = tactus.dmp.fit([demo], kernels=10)
    tactus.dmp.save_model(tmp_path / "m.json", d, ["x", "y"])
    cli = cli_error("dmp", "rollout", "--model", tmp_path / "m.json", "--dt", 5, "--out", tmp_path / "o.csv")
    with pytest.raises(ValueError) as e:
        d.rollout(dt=5)
    assert str(e.value).split("dt: ", 1)[1] == cli.split("--dt: ", 1)[1]  # "'5' is out of range; allowed: 1e-06 .. 1"
    with pytest.raises(ValueError, match="3 values; the model has 2 dimensions"):
        d.rollout(goal=[1, 2, 3])
    with pytest.raises(ValueError, match="demos"):
        tactus.dmp.fit([])
    with pytest.raises(ValueError, match="kernels"):
        tactus.dmp.fit([demo], kernels=0)
    bad = demo.copy()
    bad[5, 0] = bad[4, 0]  # time does not increase
    with pytest.raises(ValueError, match="demo 0"):
        tactus.dmp.fit([bad])
    with pytest.raises(TypeError):
        tactus.dmp.fit(["not an array"])
    with pytest.raises(ValueError, match="does not exist|cannot"):
        tactus.dmp.load_model(tmp_path / "missing.json")


def _write_episodes(path, n=12, dims=3, seed=4):
    rng = np.random.default_rng(seed)
    thetas = rng.normal(size=(n, dims))
    rewards = -np.sum((thetas - 0.5) ** 2, axis=1)
    with open(path, "w") as f:
        f.write("reward," + ",".join(f"theta_{i + 1}" for i in range(dims)) + "\n")
        for r, th in zip(rewards, thetas):
            f.write(",".join(repr(float(v)) for v in [r, *th]) + "\n")
    return thetas, rewards


def test_reps_update_and_sample_equal_cli(tmp_path):
    thetas, rewards = _write_episodes(tmp_path / "episodes.csv")
    cli = cli_json("reps", "update", "--samples", tmp_path / "episodes.csv", "--epsilon", 0.5,
                   "--policy-out", tmp_path / "policy.json")
    names, th, rw = tactus.reps.read_samples(tmp_path / "episodes.csv")
    np.testing.assert_array_equal(th, thetas)
    u = tactus.reps.update(thetas, rewards, epsilon=0.5)
    for key in ("eta", "kl", "dual", "bound_active", "effective_samples", "floored_eigenvalues"):
        assert u[key] == cli[key], key
    np.testing.assert_array_equal(u["mean"], cli["mean"])
    np.testing.assert_array_equal(u["cov"], cli["cov"])
    np.testing.assert_array_equal(u["weights"], cli["weights"])
    assert u["kl"] == pytest.approx(0.5, rel=1e-6)  # the bound is active and met
    tactus.reps.save_policy(tmp_path / "py_policy.json", u["policy"], names)
    assert (tmp_path / "py_policy.json").read_bytes() == (tmp_path / "policy.json").read_bytes()

    run_cli("reps", "sample", "--policy", tmp_path / "policy.json", "--count", 7, "--seed", 3,
            "--out", tmp_path / "draws.csv")
    names2, policy = tactus.reps.load_policy(tmp_path / "policy.json")
    draws = policy.sample(7, seed=3)
    tactus.reps.write_samples_csv(tmp_path / "py_draws.csv", names2, draws)
    assert (tmp_path / "py_draws.csv").read_bytes() == (tmp_path / "draws.csv").read_bytes()
    assert not np.array_equal(draws, policy.sample(7, seed=4))


def test_reps_bad_arguments(tmp_path):
    thetas, rewards = _write_episodes(tmp_path / "episodes.csv")
    cli = cli_error("reps", "update", "--samples", tmp_path / "episodes.csv", "--epsilon", 0)
    with pytest.raises(ValueError) as e:
        tactus.reps.update(thetas, rewards, epsilon=0)
    assert str(e.value).split("epsilon: ", 1)[1] == cli.split("--epsilon: ", 1)[1]
    with pytest.raises(ValueError, match="one reward per episode"):
        tactus.reps.update(thetas, rewards[:-1])
    bad = rewards.copy()
    bad[2] = np.nan
    with pytest.raises(ValueError):
        tactus.reps.update(thetas, bad)
    with pytest.raises(ValueError, match="count"):
        tactus.reps.GaussianPolicy.isotropic(np.zeros(2), 1.0).sample(0)


def _write_frames(path, n=6, seed=1):
    rng = np.random.default_rng(seed)
    frames = np.clip(rng.normal(5.0, 4.0, size=(n, 2, 8, 8)), 0.0, None)
    t = 0.02 * np.arange(n)
    header = ["t"] + [f"p{p}_r{r}_c{c}" for p in range(2) for r in range(8) for c in range(8)]
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for k in range(n):
            f.write(",".join(repr(float(v)) for v in [t[k], *frames[k].ravel()]) + "\n")
    return t, frames


def test_tactile_similarity_and_pca_equal_cli(tmp_path):
    t, frames = _write_frames(tmp_path / "frames.csv")
    run_cli("similarity", "--frames", tmp_path / "frames.csv", "--gamma-c", 0.05, "--out", tmp_path / "s.csv")
    s = tactus.tactile.similarity(frames, gamma_c=0.05)
    np.testing.assert_array_equal(s, np.loadtxt(tmp_path / "s.csv", delimiter=",", skiprows=1))
    # (n, cells) and (n, pads, rows, cols) are the same frames.
    np.testing.assert_array_equal(tactus.tactile.similarity(frames.reshape(len(frames), -1), gamma_c=0.05), s)
    assert np.allclose(s, s.T) and np.all(np.diag(s) >= s.max(axis=1) - 1e-9)

    cli = cli_json("pca", "--frames", tmp_path / "frames.csv", "--components", 2)
    p = tactus.tactile.pca(frames, 2)
    np.testing.assert_array_equal(p.explained_variance, cli["explained_variance"])
    np.testing.assert_array_equal(p.components, cli["components"])
    scores = p.project(frames)
    assert scores.shape == (6, 2)
    # Variance of the scores along each component is the explained variance (1/(n-1)).
    np.testing.assert_allclose(scores.var(axis=0, ddof=1), p.explained_variance, rtol=1e-9)

    t2, f2, layout = tactus.tactile.read_frames_csv(tmp_path / "frames.csv")
    np.testing.assert_array_equal(f2, frames.reshape(6, -1))
    assert layout.pads == 2 and layout.shapes == [(8, 8), (8, 8)]


def test_tactile_dtw_normalization_and_warp():
    # DTW maximizes the summed similarity along a monotone path (thesis 3.4), by hand on 2 x 2:
    # diagonal 1 + 1 = 2, right then down 1 + 5 + 1 = 7, down then right 1 + 2 + 1 = 4.
    sim, path = tactus.tactile.dtw(np.array([[1.0, 5.0], [2.0, 1.0]]))
    assert sim == 7.0 and path == [(0, 0), (0, 1), (1, 1)]
    rng = np.random.default_rng(0)
    a = np.clip(rng.normal(3, 2, size=(5, 128)), 0, None)
    s = tactus.tactile.similarity_cross(a, a)
    sim, path = tactus.tactile.dtw(s, window=0)  # a band of width 0 leaves only the diagonal
    assert path == [(i, i) for i in range(5)] and sim == pytest.approx(np.trace(s))
    z = tactus.tactile.standardize(a)
    np.testing.assert_allclose(z.mean(axis=0), 0, atol=1e-12)
    d = tactus.tactile.subtract_first_frame(a)
    np.testing.assert_array_equal(d[0], 0)
    # Warping by the identity changes nothing.
    np.testing.assert_allclose(tactus.tactile.warp(a, (0.0, 0.0, 0.0)), a, atol=1e-12)
    with pytest.raises(ValueError, match="cells per frame"):
        tactus.tactile.similarity(np.zeros((3, 100)))


def test_coupled_dmp_without_feedback_is_the_motion_rollout(tmp_path):
    demo = _write_demo(tmp_path / "demo.csv")
    motion = tactus.dmp.fit([demo], kernels=12)
    t = demo[:, 0]
    sensed_demo = np.column_stack([t, np.cos(3 * (t - t[0])), np.sin(2 * (t - t[0]))])
    sensory = tactus.dmp.fit([sensed_demo], kernels=12)
    c = tactus.dmp.CoupledDmp(motion, sensory)
    st = c.start(0.002)
    steps = 300
    positions = [st["position"]]
    for _ in range(steps):
        st = c.step(st["desired_sensation"] + 0.3)  # off the desired sensation, but no weights yet
        positions.append(st["position"])
    traj = motion.rollout(dt=0.002, duration=steps * 0.002)
    np.testing.assert_allclose(np.array(positions), traj["positions"], rtol=0, atol=1e-12)

    # Weights on every kernel: a deviation from the desired sensation drives the motion, none does not.
    theta = np.ones(2 * 2 * 1)  # motion dims x sensed dims x 1 phase
    c.set_phase_weights(theta, [0] * 12, 1)
    st = c.start(0.002)
    for _ in range(50):
        st = c.step(st["desired_sensation"])
    assert np.all(st["feedback_forcing"] == 0.0)
    st = c.step(st["desired_sensation"] + 1.0)
    assert np.all(np.abs(st["feedback_forcing"]) > 0.0)
    with pytest.raises(ValueError, match="theta"):
        c.set_phase_weights(np.ones(3), [0] * 12, 1)
    with pytest.raises(ValueError, match="sensed"):
        c.step(np.zeros(5))
