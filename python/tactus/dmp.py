"""tactus.dmp: dynamic movement primitives, the code behind `tactus-headless dmp fit / dmp rollout`.

    d = tactus.dmp.fit([demo], kernels=50)            # demo: (n, 1 + dims) array, column 0 = t
    traj = d.rollout(goal=[0.1, 0.2], dt=0.002)         # dict of new arrays (t, phase, positions, ...)
    tactus.dmp.write_trajectory_csv("out.csv", ["x", "y"], traj)   # the CLI's bytes

A sensory DMP is a Dmp fitted to sensed values; CoupledDmp(motion, sensory) couples the two through phase-wise
feedback weights and steps them with the sensed values (a Skill has both: skill.motion, skill.sensory).
"""
from ._core.dmp import CoupledDmp, Dmp, fit, load_model, read_demo_csv, save_model, write_trajectory_csv

__all__ = ["CoupledDmp", "Dmp", "fit", "load_model", "read_demo_csv", "save_model", "write_trajectory_csv"]
