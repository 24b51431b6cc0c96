"""Robots in Python (docs/robots.md, docs/recordings.md): a World of an arm scene carries the gripper
on the arm and reports its joints, recordings hold the joint angles, named by the header and
agreeing with the file's lines, and tactus.grasp grips with a scene's own gripper as the CLI does."""
import json

import numpy as np
import pytest

import tactus
from conftest import cli_json, run_cli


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


def test_world_of_an_arm_scene_moves_the_hand_through_the_arm():
    world = tactus.World("scrape-arm", seed=0)
    assert world.joint_names == [f"a{i}" for i in range(1, 8)]
    q0 = world.joint_q_rad
    g = world.gripper
    start, quat = g.hand_pose
    goal = start + np.array([0.05, 0.0, 0.0])
    g.set_target(goal, quat)
    world.step(3000)
    # The arm's impedance settles the hand near the still target (tests/engine/robot: within 2 mm),
    # turning the joints to get there, inside their limits' torques.
    assert np.linalg.norm(g.hand_pose.position_m - goal) < 0.002
    assert np.abs(world.joint_q_rad - q0).max() > np.radians(1)
    assert world.joint_torques_nm.shape == (7,)
    floating = tactus.World("scrape", seed=0)
    assert floating.joint_q_rad is None and floating.joint_names is None and floating.joint_torques_nm is None


def test_grasp_takes_the_scene_whose_gripper_grips():
    narrow = tactus.grasp("hex_key", 0.0, -2.0, -90.0, force_n=10.0, scene="grasp-narrow")
    assert narrow.frame.shape == (2, 20, 12)  # the narrow gripper's fine cells
    assert narrow.contact_count > 0 and abs(narrow.true_pose[1] + 2.0) < 0.2
    assert narrow.world.scene.name == "grasp-narrow"
    cli = cli_json("grasp", "--scene", "grasp-narrow", "--object", "hex_key", "--x", 0, "--y", -2, "--angle", -90,
                   "--force", 10)
    np.testing.assert_array_equal(narrow.true_pose, [cli["true_pose"][k] for k in ("x_cm", "y_cm", "angle_deg")])
    with pytest.raises(TypeError, match="tactus.grasp: scene must be"):
        tactus.grasp("hex_key", 0.0, 0.0, 0.0, scene=42)
