"""tactus.World, its gripper, objects and tactile frames against the CLI (same code, same numbers)."""
import gc
import sys
import threading
import time

import numpy as np
import pytest

import tactus
from conftest import cli_error, cli_json


def test_grasp_pressure_image_equals_cli():
    g = tactus.grasp("screwdriver", 1.0, 2.0, 30.0, force_n=12.0, settle_s=0.3, seed=3)
    cli = cli_json("grasp", "--object", "screwdriver", "--x", 1, "--y", 2, "--angle", 30, "--force", 12,
                   "--settle", 0.3, "--seed", 3)
    pads = cli["frame"]["pads"]
    np.testing.assert_array_equal(g.frame.pressure_kpa, np.array([p["pressure_kpa"] for p in pads]))
    np.testing.assert_array_equal(g.frame.adc, np.array([p["adc"] for p in pads]))
    assert g.frame.t == cli["frame"]["t"]
    assert g.frame.opening_m == cli["frame"]["opening_m"]
    np.testing.assert_array_equal(g.frame.accel_g, np.array(cli["frame"]["accel_g"]))
    np.testing.assert_array_equal(g.frame.normal_force_n, np.array(cli["frame"]["normal_force_n"]))
    tp = cli["true_pose"]
    assert g.true_pose == (tp["x_cm"], tp["y_cm"], tp["angle_deg"])
    assert g.contact_count == cli["contact_count"] and g.contact_count > 0
    assert g.frame.pressure_kpa.max() > 1.0  # a real grasp presses the pads
    # The grasp's world is the settled one: the object is held where the outcome says.
    assert g.world.held_object is not None
    assert g.world.in_hand_pose(g.world.held_object) == pytest.approx(g.true_pose)


def test_world_steps_like_simulate():
    cli = cli_json("simulate", "--scene", "grasp", "--seconds", 0.3, "--seed", 5)
    world = tactus.World(tactus.Scene.load("grasp"), seed=5)
    world.step(300)
    assert world.time == pytest.approx(cli["simulated_s"]) and world.steps == cli["steps"]
    by_name = {b["name"]: b for b in cli["bodies"]}
    assert world.objects, "the grasp scene has an object"
    for obj in world.objects:
        np.testing.assert_array_equal(obj.pose.position_m, np.array(by_name[obj.name]["position_m"]))


def test_cell_centres_and_shapes():
    world = tactus.World("grasp", seed=0)
    world.step(20)
    f = world.tactile()
    assert f.pressure_kpa.shape == (2, 8, 8) and f.pressure_kpa.dtype == np.float64
    assert f.adc.shape == (2, 8, 8) and f.adc.dtype == np.int32
    assert f.cell_centers_cm.shape == (2, 8, 8, 2)
    # 8 x 8 cells of 2 cm: neighbouring columns 2 cm apart along x, rows along y; pad 1 shifted 1 cm.
    c = f.cell_centers_cm
    np.testing.assert_allclose(c[0, 0, 1] - c[0, 0, 0], [2.0, 0.0])
    np.testing.assert_allclose(c[0, 1, 0] - c[0, 0, 0], [0.0, 2.0])
    np.testing.assert_allclose(c[1] - c[0], np.broadcast_to([1.0, 0.0], (8, 8, 2)), atol=1e-12)
    assert world.frame_count == 1 and f.t == pytest.approx(0.02)


def test_same_seed_same_frames_different_seed_differs():
    def run(seed):
        w = tactus.World("grasp", seed=seed)
        w.step(100)
        return w.tactile()
    a, b, c = run(1), run(1), run(2)
    np.testing.assert_array_equal(a.pressure_kpa, b.pressure_kpa)
    assert not np.array_equal(a.adc, c.adc)


def test_gripper_follows_target_and_opens():
    world = tactus.World("scrape", seed=0)
    g = world.gripper
    start, quat = g.hand_pose
    goal = start + np.array([0.0, 0.0, 0.05])
    g.set_target(goal, quat)
    np.testing.assert_allclose(g.target.position_m, goal)
    world.step(2000)
    # The impedance settles the hand within 2 mm of a still target (README, Physics).
    assert np.linalg.norm(g.hand_pose.position_m - goal) < 0.002
    g.open(0.1)
    world.step(1000)
    assert g.opening_m == pytest.approx(0.1, abs=0.005)
    g.close(20.0)
    assert g.grip_force_n == 20.0 and g.closing


def test_grip_in_hand_then_in_hand_pose():
    world = tactus.World("grasp", seed=0)
    obj = world.objects[0]
    world.grip_in_hand(obj, 1.5, -1.0, 10.0)
    world.step(200)
    x, y, a = world.in_hand_pose(obj.name)
    assert world.held_object == obj
    assert (x, y, a) == pytest.approx((1.5, -1.0, 10.0), abs=1.0)


def test_arrays_outlive_the_world():
    world = tactus.World("grasp", seed=0)
    world.step(40)
    frame = world.tactile()
    p, centres, adc = frame.pressure_kpa, frame.cell_centers_cm, frame.adc
    expected = np.array(p)
    gripper, objects = world.gripper, world.objects
    del world, frame
    gc.collect()
    np.testing.assert_array_equal(p, expected)
    assert centres.sum() == pytest.approx(centres.sum()) and adc.shape == (2, 8, 8)
    assert gripper.opening_m > 0 and objects[0].name  # handles keep their world alive
    with pytest.raises(ValueError):
        p[0, 0, 0] = 1.0  # read-only views


def test_frames_are_snapshots():
    world = tactus.World("grasp", seed=0)
    world.step(20)
    f = world.tactile()
    before = np.array(f.pressure_kpa)
    world.step(200)
    np.testing.assert_array_equal(f.pressure_kpa, before)
    assert world.tactile().t > f.t


def test_step_releases_the_gil():
    # With a huge switch interval, Python threads only trade the GIL when one releases it. The worker
    # counts its iterations while the main thread is inside world.step: without a release it would
    # never run there (count 0).
    world = tactus.World("grasp", seed=0)
    go, done = threading.Event(), threading.Event()
    count = [0]

    def worker():
        go.wait()
        while not done.is_set():
            count[0] += 1
            time.sleep(0)  # lets the main thread take the GIL back when step returns

    old = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        t = threading.Thread(target=worker)
        t.start()
        go.set()
        world.step(3000)
        during = count[0]
        done.set()
        t.join()
    finally:
        sys.setswitchinterval(old)
    assert during >= 10


def test_a_scene_file_sets_the_pads_contact_model(tmp_path):
    plain = tactus.Scene.load("scrape")
    assert plain.pad_contact == "points"
    text = open(plain.file).read()
    assert "[physics]\n" in text
    path = tmp_path / "scrape_foundation.toml"
    path.write_text(text.replace("[physics]\n", '[physics]\npad_contact = "foundation"\n', 1))
    foundation = tactus.Scene.load(str(path))
    assert foundation.pad_contact == "foundation"
    # The foundation's handle sinks 1.32 mm per pad under the grip, the points' 1.26 mm: the jaws
    # close 0.14 mm further on the 3 mm handle.
    openings = []
    for scene in (plain, foundation):
        world = tactus.World(scene, seed=0)
        world.step(1000)
        openings.append(world.gripper.opening_m)
    assert openings[0] - openings[1] > 0.05e-3


def test_bad_arguments_raise_with_the_cli_messages():
    msg = cli_error("simulate", "--scene", "no-such-scene", "--seconds", 1)
    with pytest.raises(ValueError) as e:
        tactus.Scene.load("no-such-scene")
    assert str(e.value) == msg
    with pytest.raises(ValueError) as e:
        tactus.World("no-such-scene")
    assert str(e.value) == msg
    cli = cli_error("grasp", "--object", "screwdriver", "--x", 99, "--y", 0, "--angle", 0)
    with pytest.raises(ValueError) as e:
        tactus.grasp("screwdriver", 99, 0, 0)
    assert str(e.value).split(": ", 2)[2] == cli.split(": ", 2)[2]  # "'99' is out of range; allowed: -30 .. 30"
    with pytest.raises(ValueError, match="unknown object 'nope'"):
        tactus.grasp("nope", 0, 0, 0)
    world = tactus.World("grasp")
    with pytest.raises(ValueError, match="out of range"):
        world.step(-1)
    with pytest.raises(TypeError):
        world.step("ten")
    with pytest.raises(TypeError):
        world.gripper.set_target([0.0, 0.0], [1, 0, 0, 0])
    with pytest.raises(ValueError, match="quat_wxyz"):
        world.gripper.set_target([0.0, 0.0, 1.0], [0, 0, 0, 0])
    with pytest.raises(ValueError, match="opening_m"):
        world.gripper.open(5.0)
    with pytest.raises(ValueError, match="no object 'anvil'"):
        world.in_hand_pose("anvil")
    with pytest.raises(TypeError):
        world.in_hand_pose(3)
    with pytest.raises(ValueError, match="another World"):
        tactus.World("grasp").in_hand_pose(world.objects[0])
    with pytest.raises(ValueError, match="seed"):
        tactus.World("grasp", seed=-1)
    with pytest.raises(TypeError):
        tactus.World(42)


def test_render_gives_an_rgb_image():
    world = tactus.World("grasp", seed=0)
    try:
        img = world.render(96, 64)
    except RuntimeError as e:  # no EGL device on this machine
        pytest.skip(f"no EGL: {e}")
    assert img.shape == (64, 96, 3) and img.dtype == np.uint8
    assert img.std() > 5  # a drawn scene, not a blank image
    np.testing.assert_array_equal(world.render(96, 64), img)  # same state, same pixels
    with pytest.raises(ValueError, match="width"):
        world.render(4, 64)


def test_import_needs_no_display():
    import os
    import subprocess
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    p = subprocess.run([sys.executable, "-c", "import tactus; w = tactus.World('grasp'); w.step(5); print(w.steps)"],
                       env=env, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert p.stdout.strip() == "5"
