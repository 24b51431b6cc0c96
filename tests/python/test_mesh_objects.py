"""Objects from meshes (docs/objects.md) through the Python package: tactus.grasp,
tactus.io.collect_grasps and tactus.localization take a mesh object like any other object, and a
broken mesh is a ValueError naming what is wrong."""
import numpy as np
import pytest

import tactus
from conftest import cli_json


def box_obj(a, b, c, skip=None):
    """An axis-aligned a x b x c box (metres) as OBJ text, counter-clockwise from outside;
    `skip` leaves that triangle (0-based) out, which opens the mesh."""
    verts = [((0.5 if k & 1 else -0.5) * a, (0.5 if k & 2 else -0.5) * b, (0.5 if k & 4 else -0.5) * c)
             for k in range(8)]
    quads = [(1, 3, 4, 2), (5, 6, 8, 7), (1, 2, 6, 5), (3, 7, 8, 4), (1, 5, 7, 3), (2, 4, 8, 6)]
    tris = [t for q in quads for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]
    lines = [f"v {x:.9g} {y:.9g} {z:.9g}" for x, y, z in verts]
    lines += [f"f {i} {j} {k}" for n, (i, j, k) in enumerate(tris) if n != skip]
    return "\n".join(lines) + "\n"


def mesh_object(dir_, obj_text, name="part.obj"):
    (dir_ / name).write_text(obj_text)
    toml = dir_ / "object.toml"
    toml.write_text(f'name = "user_mesh"\n\n[[part]]\nshape = "mesh"\nfile = "{name}"\nmass_kg = 0.1\n')
    return toml


def test_grasping_the_ridged_mesh_handle_lights_a_band_along_its_axis():
    # The handle's middle (x = -6 cm in the object frame) at the pad centre, along the hand's x axis.
    g = tactus.grasp("screwdriver_ridged", 6.0, 0.0, 0.0, seed=1)
    assert g.object == "screwdriver_ridged" and g.contact_count > 0
    p = np.asarray(g.frame.pressure_kpa)
    centres = np.asarray(g.frame.cell_centers_cm)
    pressed = p > 0
    assert pressed.sum() >= 6
    x, y, w = centres[..., 0][pressed], centres[..., 1][pressed], p[pressed]
    # A band: long along the 12 cm handle, narrow across its 3.3 cm diameter, on its line (y = 0).
    assert x.max() - x.min() >= 6.0, (x, y)
    assert y.max() - y.min() <= 4.0, (x, y)
    assert abs(np.average(y, weights=w)) < 1.0
    # It is the held object's triangles that press the pads: the solver's normal force on each pad
    # is the 15 N grip (within the settling's few newtons).
    assert np.all(np.abs(np.asarray(g.frame.normal_force_n) - 15.0) < 5.0), g.frame.normal_force_n
    # The same grasp as the CLI's, bit for bit.
    cli = cli_json("grasp", "--object", "screwdriver_ridged", "--x", 6, "--y", 0, "--angle", 0, "--seed", 1)
    np.testing.assert_array_equal(p, np.array([pad["pressure_kpa"] for pad in cli["frame"]["pads"]]))


def test_grasp_datasets_and_localization_take_a_mesh_object(tmp_path):
    ds = tactus.io.collect_grasps("screwdriver_ridged", 6, out=tmp_path / "ridged.jsonl", seed=2)
    assert ds.object == "screwdriver_ridged" and len(ds) == 6
    images = ds.images()
    assert images.shape == (6, 2, 8, 8)
    assert all(img.max() > 0 for img in images)  # every grasp of the handle presses the pads
    r = tactus.localization.cross_validate(str(tmp_path / "ridged.jsonl"), "voting", cv="loo")
    assert np.isfinite(r["mean_position_error_cm"])


def test_an_open_mesh_is_a_value_error_naming_the_part_and_the_open_edge(tmp_path):
    toml = mesh_object(tmp_path, box_obj(0.10, 0.04, 0.02, skip=3), "open.obj")
    with pytest.raises(ValueError, match=r"object\.toml:5: field 'part\[1\]\.file': .*open\.obj: the edge .* belongs to one triangle only"):
        tactus.grasp(str(toml), 0.0, 0.0, 0.0)


def test_a_missing_mesh_file_is_a_value_error_naming_it(tmp_path):
    toml = tmp_path / "object.toml"
    toml.write_text('[[part]]\nshape = "mesh"\nfile = "nowhere.obj"\nmass_kg = 0.1\n')
    with pytest.raises(ValueError, match=r"nowhere\.obj"):
        tactus.io.collect_grasps(str(toml), 1)


def test_a_closed_user_mesh_is_grasped(tmp_path):
    # The same box closed: the package loads it, decomposes it (cache written beside it) and holds it.
    toml = mesh_object(tmp_path, box_obj(0.10, 0.03, 0.03))
    g = tactus.grasp(str(toml), 0.0, 0.0, 0.0, seed=0)
    assert g.object == "user_mesh" and g.contact_count > 0
    assert np.asarray(g.frame.pressure_kpa).max() > 1.0
    assert (tmp_path / "part.obj.hulls").exists()
