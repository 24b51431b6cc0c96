"""tactus.io: recordings and grasp datasets, read and written by the engine's own readers and writers.

    rec = tactus.io.read_recording("demo.jsonl")
    rec.frames          # pandas DataFrame, one row per tactile frame (t, hand pose, opening, ...)
    rec.pressure_kpa    # numpy (frames, pads, rows, cols), kPa
    ds = tactus.io.read_grasp_dataset("grasps.jsonl")
    ds.images()         # numpy (grasps, pads, rows, cols); ds.true_poses: (grasps, 3)

Messages of bad files are the CLI's (ValueError naming the file, line and field).
"""
import os
from dataclasses import dataclass, field

import numpy as np

from . import _core
from ._core.io import GraspDataset, read_grasp_dataset

__all__ = ["GraspDataset", "Recording", "collect_grasps", "read_grasp_dataset", "read_recording"]


@dataclass(frozen=True)
class Recording:
    """A recording (format tactus.recording, docs/recordings.md). Every array is a new numpy array
    owned by this object (copies of the file's values), one row per frame."""

    path: str
    header: dict                 # task, scene, source, object, seed, physics_rate_hz, sensor_rate_hz, info
    layout: "_core.Layout"
    truncated: bool              # the file ended inside a line (killed while writing); that line is ignored
    version: int                 # format version (2 and later end with a closing line)
    complete: bool               # the closing line says the recording ran to its end
    completeness: str            # as the CLI says it: "complete", "incomplete: killed after N frames, S s",
                                 # "incomplete: error: WHAT after ...", "no closing line: completeness unknown"
    end: "dict | None"           # the closing line: frames, duration_s, reason; None when absent
    frames: "object"             # pandas.DataFrame of the per-frame scalars (see columns below)
    t: np.ndarray                # (n,) s
    pressure_kpa: np.ndarray     # (n, pads, rows, cols) kPa
    adc: np.ndarray              # (n, pads, rows, cols) raw counts
    opening_m: np.ndarray        # (n,)
    accel_g: np.ndarray          # (n, 2, 3) per jaw, hand frame
    normal_force_n: np.ndarray   # (n, 2)
    hand_position_m: np.ndarray  # (n, 3) measured end-effector position
    hand_quat_wxyz: np.ndarray   # (n, 4)
    target_position_m: np.ndarray
    target_quat_wxyz: np.ndarray
    object_in_hand: np.ndarray   # (n, 3) x_cm, y_cm, angle_deg; NaN where nothing was held
    # Shear channels (sensors with shear, e.g. triaxial-4x4; docs/sensors.md), None without:
    shear_n: "np.ndarray | None" = None           # (n, pads, rows, cols, 2) each taxel's tangential force, x, y, N
    friction_force_n: "np.ndarray | None" = None  # (n, 2, 2) each pad's friction force (solver), x, y, N
    # The arm's joint angles (scenes with an arm, e.g. scrape-arm), None for the floating gripper;
    # header["robot"]["joints"] names the columns:
    joint_q_rad: "np.ndarray | None" = None       # (n, joints) rad
    extra: dict = field(default_factory=dict)

    def __len__(self):
        return len(self.t)


def _frames_table(d):
    import pandas as pd  # imported here: `import tactus` does not need pandas

    cols = {"t": d["t"], "opening_m": d["opening_m"]}
    for i, axis in enumerate("xyz"):
        cols[f"hand_{axis}_m"] = d["hand_position_m"][:, i]
    for i, c in enumerate("wxyz"):
        cols[f"hand_q{c}"] = d["hand_quat_wxyz"][:, i]
    for i, axis in enumerate("xyz"):
        cols[f"target_{axis}_m"] = d["target_position_m"][:, i]
    for i, c in enumerate("wxyz"):
        cols[f"target_q{c}"] = d["target_quat_wxyz"][:, i]
    for i, name in enumerate(("object_x_cm", "object_y_cm", "object_angle_deg")):
        cols[name] = d["object_in_hand"][:, i]
    for j in range(2):
        cols[f"normal_force_{j}_n"] = d["normal_force_n"][:, j]
        for i, axis in enumerate("xyz"):
            cols[f"accel_{j}_{axis}_g"] = d["accel_g"][:, j, i]
    # Pressures as the tactile CSV names them (p0_r0_c0, ...), one column per cell.
    p = d["pressure_kpa"]
    n, pads, rows, cols_ = p.shape
    flat = p.reshape(n, -1)
    k = 0
    for pad in range(pads):
        for r in range(rows):
            for c in range(cols_):
                cols[f"p{pad}_r{r}_c{c}"] = flat[:, k]
                k += 1
    # Shear as the tactile CSV names it (shear_x_p0_r0_c0, ..., shear_y_...), after the pressures.
    if d.get("shear_n") is not None:
        s = d["shear_n"].reshape(n, -1, 2)
        for i, axis in enumerate("xy"):
            k = 0
            for pad in range(pads):
                for r in range(rows):
                    for c in range(cols_):
                        cols[f"shear_{axis}_p{pad}_r{r}_c{c}"] = s[:, k, i]
                        k += 1
    # The arm's joint angles, one column per joint (q_a1_rad, ...), last.
    if d.get("joint_q_rad") is not None:
        for i, name in enumerate(d["header"]["robot"]["joints"]):
            cols[f"q_{name}_rad"] = d["joint_q_rad"][:, i]
    return pd.DataFrame(cols)


def read_recording(path):
    """Reads a recording with the engine's reader (as the CLI and the studio do) and returns a
    Recording: `frames` is a pandas DataFrame with columns t, opening_m, hand_x_m .. hand_qz,
    target_x_m .. target_qz, object_x_cm, object_y_cm, object_angle_deg, normal_force_{0,1}_n,
    accel_{0,1}_{x,y,z}_g, p{pad}_r{row}_c{col} (kPa) and, for sensors with shear channels,
    shear_x_p{pad}_r{row}_c{col} and shear_y_... (N), and in scenes with an arm q_{joint}_rad: `frames.to_csv(path, index=False)` is a frames CSV
    that `tactus-headless pca/similarity/phases --channels both` read. The arrays are numpy."""
    d = _core.io._read_recording(str(path))
    return Recording(path=str(path), header=d["header"], layout=d["layout"], truncated=d["truncated"],
                     version=d["version"], complete=d["complete"], completeness=d["completeness"], end=d["end"],
                     frames=_frames_table(d), t=d["t"], pressure_kpa=d["pressure_kpa"], adc=d["adc"],
                     opening_m=d["opening_m"], accel_g=d["accel_g"], normal_force_n=d["normal_force_n"],
                     hand_position_m=d["hand_position_m"], hand_quat_wxyz=d["hand_quat_wxyz"],
                     target_position_m=d["target_position_m"], target_quat_wxyz=d["target_quat_wxyz"],
                     object_in_hand=d["object_in_hand"], shear_n=d["shear_n"], friction_force_n=d["friction_force_n"],
                     joint_q_rad=d["joint_q_rad"])


def collect_grasps(object, count, out=None, force_n=15.0, offset_cm=None, angle_min_deg=None, angle_max_deg=None,
                   frames=1, scene="grasp", seed=0, progress=None, sensor=None):
    """Collects a grasp dataset as `tactus-headless grasps --object OBJECT --count N` does (same code,
    ranges and defaults; `out` gets the same bytes) and returns it as a GraspDataset. The grasps run
    without the GIL; progress(done, total) is called with it. sensor: None (the scene's) or a preset
    name (tactus.sensor_names()) or sensor file path, as tactus.Scene.with_sensor."""
    return _core.io.collect_grasps(object, count, None if out is None else os.fspath(out), force_n, offset_cm,
                                   angle_min_deg, angle_max_deg, frames, os.fspath(scene), seed, progress,
                                   None if sensor is None else os.fspath(sensor))
