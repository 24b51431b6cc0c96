"""Sensors from files in Python (docs/sensors.md): choosing a preset for a World, a Scene or a grasp
collection, shear channels of frames and recordings, and the message for a sensor that does not exist."""
import json
import pathlib

import numpy as np
import pytest

import tactus
from conftest import cli_json, run_cli

SCRAPE_SCENE = pathlib.Path(__file__).resolve().parents[2] / "assets" / "scenes" / "scrape.toml"


def held_frame(sensor, steps=600):
    world = tactus.World("grasp", seed=0, sensor=sensor)
    world.step(steps)
    return world, world.tactile()


def test_sensor_names_are_the_presets():
    assert {"thesis-8x8", "fine-16x16", "triaxial-4x4"} <= set(tactus.sensor_names())


def test_a_16x16_world_frame_has_16x16_pads_and_a_grip_lights_cells():
    world, f = held_frame("fine-16x16")
    assert world.scene.sensor == "fine-16x16"
    assert f.shape == (2, 16, 16) and f.pressure_kpa.shape == (2, 16, 16) and f.adc.shape == (2, 16, 16)
    # 10 mm cells: neighbouring centres 1 cm apart along x (columns) and y (rows).
    c = f.cell_centers_cm
    np.testing.assert_allclose(c[0, 0, 1] - c[0, 0, 0], [1.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(c[0, 1, 0] - c[0, 0, 0], [0.0, 1.0], atol=1e-12)
    # The held screwdriver presses both pads: a band of lit cells, not the whole pad.
    for pad in range(2):
        lit = int((f.pressure_kpa[pad] > 0.5).sum())
        assert 4 <= lit < 200, f"pad {pad}: {lit} lit cells"
    assert not f.has_shear and f.shear_n is None  # the fine preset has no shear channels
    # The default sensor is unchanged by the option: None is the scene's own.
    _, d = held_frame(None, steps=20)
    assert d.shape == (2, 8, 8)


def test_scene_with_sensor_is_the_world_sensor_option():
    scene = tactus.Scene.load("grasp").with_sensor("triaxial-4x4")
    assert scene.sensor == "triaxial-4x4" and scene.sensor_rate_hz == 100.0  # the file's scan rate
    a = tactus.World(scene, seed=1)
    b = tactus.World("grasp", seed=1, sensor="triaxial-4x4")
    a.step(300)
    b.step(300)
    np.testing.assert_array_equal(a.tactile().pressure_kpa, b.tactile().pressure_kpa)
    assert tactus.Scene.load("grasp").sensor == "thesis-8x8"  # the loaded scene is not changed


def test_shear_of_a_held_tool_sums_to_each_pads_friction_and_carries_the_weight():
    world, f = held_frame("triaxial-4x4")
    assert f.has_shear and f.shear_n.shape == (2, 4, 4, 2)
    assert f.friction_force_n.shape == (2, 2)
    for pad in range(2):
        np.testing.assert_allclose(f.shear_n[pad].reshape(-1, 2).sum(axis=0), f.friction_force_n[pad], atol=1e-9)
    # Independent of the sensor model: the statics of the held tool (hand pointing down, its
    # weight along hand +y) -- the pads' friction carries it.
    weight_n = world.objects[0].mass_kg * 9.81
    total = f.shear_n.reshape(-1, 2).sum(axis=0)
    assert total[1] == pytest.approx(weight_n, rel=0.1)
    assert abs(total[0]) < 0.1 * weight_n


def test_bad_sensor_names_raise_naming_the_presets():
    for make in (lambda: tactus.World("grasp", sensor="no-such-sensor"),
                 lambda: tactus.grasp("screwdriver", 0.0, 0.0, 0.0, sensor="no-such-sensor"),
                 lambda: tactus.Scene.load("grasp").with_sensor("no-such-sensor"),
                 lambda: tactus.io.collect_grasps("screwdriver", 1, sensor="no-such-sensor")):
        with pytest.raises(ValueError) as e:
            make()
        msg = str(e.value)
        assert "no-such-sensor" in msg
        for preset in ("fine-16x16", "thesis-8x8", "triaxial-4x4"):
            assert preset in msg
    with pytest.raises(ValueError, match="does not exist"):
        tactus.World("grasp", sensor="missing/sensor.toml")


def test_collect_grasps_with_a_sensor_writes_its_layout(tmp_path):
    ds = tactus.io.collect_grasps("screwdriver", 2, out=tmp_path / "g.jsonl", sensor="triaxial-4x4", seed=1)
    assert ds.images().shape == (2, 2, 4, 4)
    assert ds.images().max() > 0.5
    first = json.loads((tmp_path / "g.jsonl").read_text().splitlines()[0])
    assert first["layout"]["pads"][0]["rows"] == 4


@pytest.fixture(scope="module")
def scrape_with_shear(tmp_path_factory):
    """One scripted scraping demonstration with the triaxial sensor: the blade drags on the table."""
    d = tmp_path_factory.mktemp("shear_demo")
    scene = d / "scrape-triaxial.toml"
    scene.write_text(SCRAPE_SCENE.read_text() + '\n[tactile]\nsensor = "triaxial-4x4"\n')
    run_cli("teach", "--task", "scrape", "--demos", 1, "--scene", scene, "--out", d / "demos", "--seed", 1)
    return sorted((d / "demos").glob("*.jsonl"))[0]


def test_recording_shear_sums_to_the_friction_of_the_dragged_grip(scrape_with_shear, tmp_path):
    rec = tactus.io.read_recording(scrape_with_shear)
    n = len(rec)
    assert rec.shear_n.shape == (n, 2, 4, 4, 2) and rec.friction_force_n.shape == (n, 2, 2)
    sums = rec.shear_n.reshape(n, 2, 16, 2).sum(axis=2)
    np.testing.assert_allclose(sums, rec.friction_force_n, atol=1e-9)
    # The scrape drags the blade: the pads' friction changes over the take.
    assert np.ptp(np.linalg.norm(rec.friction_force_n.sum(axis=1), axis=1)) > 0.05
    lines = [json.loads(x) for x in scrape_with_shear.read_text().splitlines()[1:] if '"t"' in x]
    np.testing.assert_array_equal(rec.shear_n[:, :, :, :, 0].reshape(n, -1), [np.ravel(f["shear_x_n"]) for f in lines])
    # The frames table's tactile columns, written as CSV, are a frames CSV with shear for the analysis commands.
    df = rec.frames
    np.testing.assert_array_equal(df["shear_y_p1_r2_c3"], rec.shear_n[:, 1, 2, 3, 1])
    path = tmp_path / "frames.csv"
    tactile = [c for c in df.columns if c == "t" or c[0] == "p" or c.startswith("shear_")]
    df[tactile].to_csv(path, index=False)
    both = cli_json("pca", "--frames", path, "--components", 1, "--channels", "both")
    assert both["cells"] == 96 and both["channels"] == "both"
    pressure = cli_json("pca", "--frames", path, "--components", 1)
    assert pressure["cells"] == 32
    # And tactus.tactile reads the shear columns back, bit for bit.
    t, frames, layout, shear = tactus.tactile.read_frames_csv(path, with_shear=True)
    np.testing.assert_array_equal(shear, rec.shear_n.reshape(n, 32, 2))
    np.testing.assert_array_equal(frames, rec.pressure_kpa.reshape(n, 32))
    assert len(tactus.tactile.read_frames_csv(path)) == 3  # without the option: as before


def test_grasp_with_a_sensor():
    g = tactus.grasp("screwdriver", 1.0, 0.0, 20.0, seed=2, sensor="triaxial-4x4")
    assert g.frame.shape == (2, 4, 4) and g.frame.has_shear
    np.testing.assert_allclose(g.frame.shear_n.sum(axis=(1, 2)), g.frame.friction_force_n, atol=1e-9)
    assert g.world.scene.sensor == "triaxial-4x4"
    assert tactus.grasp("screwdriver", 1.0, 0.0, 20.0, seed=2).frame.shape == (2, 8, 8)


def test_recording_without_shear_has_none(tmp_path):
    run_cli("teach", "--task", "scrape", "--demos", 1, "--out", tmp_path, "--seed", 1)
    rec = tactus.io.read_recording(sorted(tmp_path.glob("*.jsonl"))[0])
    assert rec.shear_n is None and rec.friction_force_n is None
    assert not any(c.startswith("shear_") for c in rec.frames.columns)


def test_an_environment_takes_a_scene_file_naming_a_sensor(tmp_path):
    scene = tmp_path / "grasp-fine.toml"
    scene.write_text((SCRAPE_SCENE.parent / "grasp.toml").read_text() + '\n[tactile]\nsensor = "fine-16x16"\n')
    env = tactus.envs.InHandPoseEnv(scene=scene)
    obs, _ = env.reset(seed=0)
    assert env.observation_space["pressure_kpa"].shape == (2, 16, 16)
    assert obs["pressure_kpa"].shape == (2, 16, 16) and obs["pressure_kpa"].max() > 0.5
