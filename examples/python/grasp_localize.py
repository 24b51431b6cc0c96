"""A scripted grasp-and-localize loop on InHandPose-v0: grasp a tool at a random pose, estimate
its pose from the tactile image alone, answer, read the error; repeat.

    PYTHONPATH=build/release/python .venv/bin/python examples/python/grasp_localize.py --episodes 20

The estimator is deliberately simple (no training): the pressure-weighted centroid of the pressed
cells is taken as the tool's grip point, the principal axis of the pressed cells as its handle's
direction (of the two opposite directions, the one inside the object file's reachable angle
range), and the object file's grip point (assets/objects/NAME.toml, [grasp] grip_point_m) gives
the reference frame's origin from there. The baseline answers the middle of the reachable ranges
(grip point at the pad centre, angle 0). Learned localizers (tactus-headless localize, or your
own) should beat both.
"""
import argparse
import json
import math
import os
import tomllib

import numpy as np

import tactus  # noqa: F401  (registers the environments)
import tactus.envs
from tactus import _core


def object_grasp(name):
    """(grip point (x, y) in cm, (angle min, angle max) in degrees) from the object's file."""
    with open(os.path.join(_core.envs.assets_dir(), "objects", name + ".toml"), "rb") as f:
        grasp = tomllib.load(f)["grasp"]
    return 100.0 * np.array(grasp["grip_point_m"], dtype=np.float64), tuple(grasp["angle_deg"])


def frame_origin(grip_cm, angle_deg, grip_point_cm):
    """The reference frame's origin that puts the object's grip point at `grip_cm`."""
    a = math.radians(angle_deg)
    rotated = np.array([math.cos(a) * grip_point_cm[0] - math.sin(a) * grip_point_cm[1],
                        math.sin(a) * grip_point_cm[0] + math.cos(a) * grip_point_cm[1]])
    return grip_cm - rotated


def estimate(pressure_kpa, centers_cm, grip_point_cm, angle_range_deg):
    p = pressure_kpa.reshape(-1).astype(np.float64)
    xy = centers_cm.reshape(-1, 2)
    if p.sum() <= 0:
        return baseline(grip_point_cm)
    w = p / p.sum()
    centroid = w @ xy
    d = xy - centroid
    cov = (w[:, None] * d).T @ d
    _, vectors = np.linalg.eigh(cov)
    axis = vectors[:, -1]  # the direction of largest spread: along the handle
    angle = math.degrees(math.atan2(axis[1], axis[0]))
    lo, hi = angle_range_deg
    middle = 0.5 * (lo + hi)
    candidates = [angle, angle + 180.0, angle - 180.0]
    angle = min(candidates, key=lambda c: abs(c - middle))
    angle = float(np.clip(angle, lo, hi))
    x, y = frame_origin(centroid, angle, grip_point_cm)
    return np.array([x, y, angle])


def baseline(grip_point_cm):
    x, y = frame_origin(np.zeros(2), 0.0, grip_point_cm)
    return np.array([x, y, 0.0])


def run(episodes=20, seed=1, objects=None):
    env = tactus.envs.make("InHandPose-v0", **({"objects": objects} if objects else {}))
    centers = env.unwrapped.cell_centers_cm
    scripted, base, errors = [], [], []
    obs, info = env.reset(seed=seed)
    for _ in range(episodes):
        grip_point, angles = object_grasp(info["object"])
        guess = estimate(obs["pressure_kpa"], centers, grip_point, angles)
        _, reward, _, _, step_info = env.step(guess)
        scripted.append(reward)
        errors.append((step_info["position_error_cm"], step_info["angle_error_deg"]))
        # The baseline's answer to the same grasp, scored the same way (the reward formula).
        x, y, angle = baseline(grip_point)
        tx, ty, ta = step_info["true_pose"]
        sym = step_info["symmetry_deg"]
        da = abs((angle - ta + 180.0) % 360.0 - 180.0)
        if sym > 0:
            da = min(da % sym, sym - da % sym)
        base.append(-(math.hypot(x - tx, y - ty) + da / 6.0))
        obs, info = env.reset()
    env.close()
    e = np.array(errors)
    result = {"episodes": episodes, "mean_reward": float(np.mean(scripted)), "baseline_mean_reward": float(np.mean(base)),
              "mean_position_error_cm": float(e[:, 0].mean()), "mean_angle_error_deg": float(e[:, 1].mean())}
    print(json.dumps(result))
    return result


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--episodes", type=int, default=20)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--object", action="append", help="tool(s) to grasp (default: the five thesis tools)")
    a = p.parse_args(argv)
    if a.episodes < 1:
        p.error("need --episodes >= 1")
    return run(a.episodes, a.seed, a.object)


if __name__ == "__main__":
    main()
