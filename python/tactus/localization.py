"""tactus.localization: in-hand localization, the code behind `tactus-headless localize ...`.

    r = tactus.localization.cross_validate("grasps.jsonl", "voting", cv="loo")
    r["mean_position_error_cm"], r["per_trial"][0]["modes"]
    tactus.localization.fit("grasps.jsonl", "voting", out="model.json")
    tactus.localization.infer("model.json", "new_grasps.jsonl")

Each returns the dict the CLI prints with --json (built by the same C++ function), so fields added to
the CLI's output appear here too. Datasets: tactus.io.read_grasp_dataset / collect_grasps.
"""
import os

from ._core import localization as _loc

__all__ = ["cross_validate", "fit", "infer"]


def cross_validate(data, method, cv="loo", group_size=None, modes=3, seed=0, **options):
    """Cross-validates `method` (voting, icp, phor) on the grasp dataset file `data` as
    `tactus-headless localize --data DATA --method METHOD --cv loo|l10o` and returns the dict it prints
    with --json (each estimate's `modes` carry `weight` and `cov`, the 3 x 3 covariance in cm, cm,
    deg, scaled by the inner-cross-validation calibration; `calibration` the coverage of the
    held-out errors at 1, 2, 3 sd, `calibration_raw` that of the unscaled spread). `options` are the
    CLI's method options with underscores (threshold_kpa, frames (last, mean, fuse), explore,
    fuse_phases (comma-separated from "closing,settling,rest,lift", default "rest"), neighbors,
    bandwidth_cm, bandwidth_deg, relative_pose, grid_rotations, mean_shift_starts, angle_prior,
    angle_margin_deg, angle_gap_deg, icp_init,
    icp_starts, icp_weight, icp_iterations, codebook, particles, calibration_folds,
    calibration_trials), with its defaults and ranges. Runs without the GIL."""
    return _loc.cross_validate(os.fspath(data), method, cv, group_size, modes, seed, **options)


def fit(data, method, out, seed=0, **options):
    """Fits a model of `method` on every grasp of `data` and writes it to `out` (the bytes of
    `localize fit`); returns what that command prints. The file also stores the spread scale fitted
    by an inner cross-validation on those grasps (`spread_scale`: position, angle, trials, folds;
    calibration_folds=0: factor 1). Options as for cross_validate."""
    return _loc.fit(os.fspath(data), method, os.fspath(out), seed, **options)


def infer(model, data, modes=3, seed=0, explore=False):
    """Localizes every grasp of `data` on its own with the saved `model` (`localize infer`; explore:
    also the grasps' exploratory re-grasp frames, as `--explore`). Every mode's `cov` is scaled by
    the model file's spread scale; the result's `spread_scale` says which factors were applied
    (`source` "model file", or "none" for a file written before models stored it: factor 1)."""
    return _loc.infer(os.fspath(model), os.fspath(data), modes, seed, explore)
