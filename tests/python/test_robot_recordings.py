"""Recordings of the arm scenes in Python (docs/recordings.md, docs/robots.md): the arm's joint
angles come with the frames, named by the header, and agree with the file's lines."""
import json

import numpy as np

import tactus
from conftest import run_cli


def test_arm_recording_carries_the_joint_angles_in_the_header_order(tmp_path):
    run_cli("teach", "--task", "scrape", "--demos", 1, "--scene", "scrape-arm", "--out", tmp_path / "demos", "--seed", 2)
    path = sorted((tmp_path / "demos").glob("*.jsonl"))[0]
    rec = tactus.io.read_recording(path)
    joints = rec.header["robot"]["joints"]
    assert rec.header["robot"]["urdf"] == "lwr4_arm.urdf" and joints == [f"a{i}" for i in range(1, 8)]
    n = len(rec)
    assert rec.joint_q_rad.shape == (n, 7)
    lines = [json.loads(x) for x in path.read_text().splitlines()[1:] if '"t"' in x]
    np.testing.assert_array_equal(rec.joint_q_rad, [f["joint_q_rad"] for f in lines])
    np.testing.assert_array_equal(rec.frames["q_a4_rad"], rec.joint_q_rad[:, 3])
    # The scrape moves the arm: some joint swings by more than 3 degrees over the take.
    assert np.ptp(rec.joint_q_rad, axis=0).max() > np.radians(3)


def test_floating_gripper_recordings_have_no_joint_angles(tmp_path):
    run_cli("teach", "--task", "scrape", "--demos", 1, "--out", tmp_path / "demos", "--seed", 2)
    rec = tactus.io.read_recording(sorted((tmp_path / "demos").glob("*.jsonl"))[0])
    assert rec.joint_q_rad is None and "robot" not in rec.header
    assert not any(c.startswith("q_") for c in rec.frames.columns)
