"""The examples in examples/python/, each run on small settings."""
import importlib.util
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python"


def load(name):
    spec = importlib.util.spec_from_file_location(name, EXAMPLES / (name + ".py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_reps_weights_meet_the_kl_bound_and_favour_the_best_episodes():
    reps = load("reps_weights")
    rewards = np.array([-10.0, -3.0, -7.0, -1.0, -20.0, -2.5])
    for epsilon in (0.1, 0.5, 1.0):
        w, eta = reps.reps_weights(rewards, epsilon)
        assert w.sum() == pytest.approx(1.0)
        # The dual's optimum makes the bound active: KL(p || uniform) = epsilon (independent formula).
        assert reps.kl_to_uniform(w) == pytest.approx(epsilon, rel=1e-3)
        assert np.argmax(w) == np.argmax(rewards) and np.argmin(w) == np.argmin(rewards)
        assert eta > 0


def test_reps_example_runs_on_the_weights_environment(capsys):
    result = load("reps_weights").main(["--updates", "1", "--episodes", "3", "--seed", "2"])
    assert [s["set"] for s in result["sets"]] == [0, 1]
    assert all(np.isfinite(s["mean_reward"]) and s["mean_reward"] < 0 for s in result["sets"])
    assert len(result["final_mean"]) == 18 and any(v != 0 for v in result["final_mean"])
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [line["set"] for line in lines] == [0, 1]


def test_ppo_example_trains_briefly():
    pytest.importorskip("stable_baselines3", reason="Stable-Baselines3 is optional (PyTorch is large): "
                                                    ".venv/bin/pip install stable-baselines3 to run this example")
    result = load("ppo_scrape").main(["--timesteps", "64", "--n-steps", "32", "--eval-episodes", "1"])
    assert np.isfinite(result["return_after"]) and np.isfinite(result["zero_correction_return"])


def test_recording_heatmaps_example_reads_a_cli_recording(tmp_path):
    cli = os.environ.get("TACTUS_HEADLESS_BIN")
    if not cli:
        pytest.skip("TACTUS_HEADLESS_BIN is not set (ctest sets it)")
    subprocess.run([cli, "teach", "--task", "scrape", "--demos", "1", "--seed", "3", "--out", str(tmp_path / "demos")],
                   check=True, capture_output=True)
    recording = sorted((tmp_path / "demos").glob("*.jsonl"))[0]
    out = tmp_path / "heat.png"
    summary = load("recording_heatmaps").main([str(recording), "--out", str(out)])
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    lines = [json.loads(line) for line in recording.read_text().splitlines()]
    # Header, frames, and the closing line of a complete recording (docs/recordings.md).
    assert "end" in lines[-1] and lines[-1]["end"]["frames"] == len(lines) - 2
    frames = lines[1:-1]
    assert summary["frames"] == len(frames) and summary["pads"] == 2
    # The strongest frame is the one with the largest summed pressure, found here independently.
    sums = [np.sum(frame["pressure_kpa"]) for frame in frames]
    assert summary["strongest_frame"] == int(np.argmax(sums))
    assert summary["max_pressure_kpa"] > 1.8  # above the detection threshold: the blade touched


def test_scripted_localizer_beats_the_baseline():
    result = load("grasp_localize").main(["--episodes", "12", "--seed", "1"])
    assert result["mean_reward"] > result["baseline_mean_reward"]
    assert result["mean_position_error_cm"] < 5.0
