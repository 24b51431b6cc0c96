"""tactus.dmp: dynamic movement primitives, the code behind `tactus-headless dmp fit / dmp rollout`.

    d = tactus.dmp.fit([demo], kernels=50)            # demo: (n, 1 + dims) array, column 0 = t
    traj = d.rollout(goal=[0.1, 0.2], dt=0.002)         # dict of new arrays (t, phase, positions, ...)
    tactus.dmp.write_trajectory_csv("out.csv", ["x", "y"], traj)   # the CLI's bytes

Sensory DMPs and the tactile coupling of skills live in tactus.skill (a Skill's motion and sensory DMPs).
"""
from ._core.dmp import Dmp, fit, load_model, read_demo_csv, save_model, write_trajectory_csv

__all__ = ["Dmp", "fit", "load_model", "read_demo_csv", "save_model", "write_trajectory_csv"]
