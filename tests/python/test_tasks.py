"""tactus.skill.build, tactus.learn, tactus.io and tactus.localization against the CLI: the same
JSON, the same file bytes, the CLI's messages."""
import json
import os
import shutil

import numpy as np
import pytest

import tactus
from conftest import cli_error, cli_json, run_cli


@pytest.fixture(scope="module")
def demos(tmp_path_factory):
    d = tmp_path_factory.mktemp("demos")
    run_cli("teach", "--task", "scrape", "--demos", 3, "--out", d, "--seed", 2)
    return d


def test_read_recording_matches_the_file(demos):
    path = sorted(demos.glob("*.jsonl"))[0]
    rec = tactus.io.read_recording(path)
    lines = [json.loads(line) for line in path.read_text().splitlines() if line.strip()]
    frames = [x for x in lines[1:] if "t" in x]
    assert len(rec) == len(frames) > 10
    assert rec.header["task"] == "scrape" and rec.header["seed"] == lines[0]["seed"]
    np.testing.assert_array_equal(rec.t, [f["t"] for f in frames])
    np.testing.assert_array_equal(rec.pressure_kpa.reshape(len(frames), -1),
                                  [np.ravel(f["pressure_kpa"]) for f in frames])
    np.testing.assert_array_equal(rec.opening_m, [f["opening_m"] for f in frames])
    df = rec.frames
    assert list(df["t"]) == list(rec.t) and df.shape[0] == len(frames)
    np.testing.assert_array_equal(df["p1_r3_c4"], rec.pressure_kpa[:, 1, 3, 4])
    np.testing.assert_array_equal(df[["hand_x_m", "hand_y_m", "hand_z_m"]].to_numpy(), rec.hand_position_m)
    assert not rec.truncated
    assert rec.complete and rec.completeness == "complete" and rec.end["frames"] == len(frames)


def test_killed_recording_reads_as_incomplete_and_skill_build_refuses_it(demos, tmp_path):
    # A recording cut inside a line after its 20th frame, as a kill leaves it (no closing line).
    src = sorted(demos.glob("*.jsonl"))[0]
    lines = src.read_text().splitlines(keepends=True)
    cut = tmp_path / "killed"
    cut.mkdir()
    for f in sorted(demos.glob("*.jsonl"))[1:]:
        shutil.copy(f, cut / f.name)
    (cut / src.name).write_text("".join(lines[:21]) + lines[21][:30])
    rec = tactus.io.read_recording(cut / src.name)
    assert rec.truncated and not rec.complete and rec.end is None and len(rec) == 20
    assert rec.completeness.startswith("incomplete: killed after 20 frames")
    cli = cli_error("skill", "build", "--demos", cut, "--out", tmp_path / "s.json", "--no-figures")
    with pytest.raises(ValueError) as e:
        tactus.skill.build(cut, tmp_path / "s.json", figures=False)
    assert str(e.value).split(": ", 1)[1] == cli.split(": ", 1)[1]  # the same list of refused files
    assert not (tmp_path / "s.json").exists()
    r = tactus.skill.build(cut, tmp_path / "s.json", figures=False, allow_incomplete=True)
    assert r["demonstrations"] == 3 and r["demonstrations_used"][0]["completeness"] == rec.completeness


def test_read_recording_bad_file(tmp_path):
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"format": "something-else"}\n')
    with pytest.raises(ValueError, match="bad.jsonl"):
        tactus.io.read_recording(bad)


def test_skill_build_equals_cli(demos, tmp_path):
    cli = cli_json("skill", "build", "--demos", demos, "--out", tmp_path / "cli_skill.json", "--no-figures", "--seed", 1)
    py = tactus.skill.build(demos, tmp_path / "py_skill.json", figures=False, seed=1)
    assert (tmp_path / "py_skill.json").read_bytes() == (tmp_path / "cli_skill.json").read_bytes()
    cli.pop("skill"), py.pop("skill")
    assert py == cli
    skill = tactus.skill.load(tmp_path / "py_skill.json")
    assert skill.feedback_size == skill.components * skill.phase_count * 3 == py["feedback_weights"]
    with pytest.raises(ValueError) as e:
        tactus.skill.build(demos, tmp_path / "x.json", phases=9)
    cli_msg = cli_error("skill", "build", "--demos", demos, "--out", tmp_path / "x.json", "--phases", 9)
    assert str(e.value).split("phases: ", 1)[1] == cli_msg.split("--phases: ", 1)[1]
    with pytest.raises(ValueError, match="localization_model"):
        tactus.skill.build(demos, tmp_path / "x.json", align="voting")
    assert not (tmp_path / "x.json").exists()


def test_learn_equals_cli_and_calls_back(demos, tmp_path):
    skill = tmp_path / "skill.json"
    tactus.skill.build(demos, skill, figures=False)
    args = dict(updates=1, episodes=2, runs=1, threads=1, seed=5)
    cli = cli_json("learn", "--skill", skill, "--scene", "scrape-elevated", "--updates", 1, "--episodes", 2,
                   "--runs", 1, "--threads", 1, "--seed", 5, "--out", tmp_path / "cli")
    calls = []
    py = tactus.learn(skill, "scrape-elevated", out=tmp_path / "py",
                      progress=lambda *a: calls.append(a), **args)
    for k in ("figure", "timing"):  # timing: the wall clock, different in every run
        cli.pop(k), py.pop(k)
    assert py == cli
    assert [c[:3] for c in calls] == [("scrape-elevated", 0, 0), ("scrape-elevated", 0, 1)]
    for name in ("learning_scrape-elevated.json", "rewards_scrape-elevated.csv", "skill_scrape-elevated.json"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    assert (tmp_path / "py" / "fig4_4.png").stat().st_size > 1000
    assert json.loads((tmp_path / "py" / "timing.json").read_text())["tasks"][0]["scene"] == "scrape-elevated"

    def boom(*a):
        raise RuntimeError("stop here")
    with pytest.raises(RuntimeError, match="stop here"):
        tactus.learn(skill, "scrape-elevated", progress=boom, **args)
    with pytest.raises(ValueError, match="episodes"):
        tactus.learn(skill, "scrape-elevated", episodes=1)
    with pytest.raises(ValueError, match="unknown scene"):
        tactus.learn(skill, "nowhere", **args)


def test_grasp_dataset_from_python_equals_cli(tmp_path):
    run_cli("grasps", "--object", "tape", "--count", 2, "--seed", 1, "--out", tmp_path / "cli.jsonl")
    progress = []
    ds = tactus.io.collect_grasps("tape", 2, out=tmp_path / "py.jsonl", seed=1,
                                  progress=lambda done, total: progress.append((done, total)))
    assert (tmp_path / "py.jsonl").read_bytes() == (tmp_path / "cli.jsonl").read_bytes()
    assert progress[-1] == (2, 2)
    back = tactus.io.read_grasp_dataset(tmp_path / "cli.jsonl")
    assert back.object == ds.object == "tape" and len(back) == 2
    assert back.images().shape == (2, 2, 8, 8) and back.true_poses.shape == (2, 3)
    assert back.images().max() > 0
    back.write(tmp_path / "again.jsonl")
    assert (tmp_path / "again.jsonl").read_bytes() == (tmp_path / "cli.jsonl").read_bytes()
    with pytest.raises(ValueError, match="count"):
        tactus.io.collect_grasps("tape", 0)


def test_localization_equals_cli(tmp_path):
    data = tmp_path / "synth.jsonl"
    run_cli("localize", "synth", "--tool", "tapered-handle", "--count", 24, "--seed", 2, "--out", data)
    cli = cli_json("localize", "--data", data, "--method", "voting", "--cv", "loo", "--bandwidth-cm", 1.5)
    py = tactus.localization.cross_validate(str(data), "voting", cv="loo", bandwidth_cm=1.5)
    assert py == cli
    assert py["mean_position_error_cm"] < 3.0  # it localizes (synthetic images, no physics)
    best = py["per_trial"][0]["modes"][0]  # the uncertainty of issue 20 reaches Python as the CLI prints it
    cov = np.array(best["cov"])
    assert cov.shape == (3, 3) and np.allclose(cov, cov.T) and np.all(np.diag(cov) > 0)
    assert 0.0 < best["weight"] <= 1.0
    cli_fused = cli_json("localize", "--data", data, "--method", "voting", "--cv", "l10o", "--frames", "fuse")
    assert tactus.localization.cross_validate(str(data), "voting", cv="l10o", frames="fuse") == cli_fused

    cli_fit = cli_json("localize", "fit", "--data", data, "--method", "icp", "--out", tmp_path / "cli_model.json")
    py_fit = tactus.localization.fit(str(data), "icp", str(tmp_path / "py_model.json"))
    assert (tmp_path / "py_model.json").read_bytes() == (tmp_path / "cli_model.json").read_bytes()
    cli_fit.pop("model"), py_fit.pop("model")
    assert py_fit == cli_fit
    cli_inf = cli_json("localize", "infer", "--model", tmp_path / "cli_model.json", "--data", data)
    py_inf = tactus.localization.infer(str(tmp_path / "cli_model.json"), str(data))
    assert py_inf == cli_inf
    # The model file carries its spread scale (inner cross-validation at fit); infer applies it and says so.
    assert py_fit["spread_scale"]["folds"] == 5 and py_fit["spread_scale"]["trials"] == 20
    assert py_inf["spread_scale"]["source"] == "model file"
    assert py_inf["spread_scale"]["position"] == py_fit["spread_scale"]["position"]

    msg = cli_error("localize", "--data", data, "--method", "icp", "--cv", "loo", "--codebook", 5)
    with pytest.raises(ValueError) as e:
        tactus.localization.cross_validate(str(data), "icp", codebook=5)
    assert "applies to phor only" in msg and "applies to phor only" in str(e.value)
    with pytest.raises(ValueError, match="choose one of voting|icp|phor"):
        tactus.localization.cross_validate(str(data), "magic")
    with pytest.raises(TypeError, match="unknown option 'bandwith_cm'"):
        tactus.localization.cross_validate(str(data), "voting", bandwith_cm=2)
