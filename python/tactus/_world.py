"""tactus.grasp: one grasp as `tactus-headless grasp` performs it."""
from dataclasses import dataclass

from . import _core


@dataclass(frozen=True)
class GraspResult:
    """A performed grasp. `world` is left in the settled state (step it further, render it);
    `frame` is the first full tactile frame read after settling (the CLI's `frame`)."""

    object: str
    requested_pose: tuple  # (x_cm, y_cm, angle_deg)
    true_pose: tuple       # (x_cm, y_cm, angle_deg) after settling
    opening_m: float
    grip_force_n: float
    contact_count: int
    frame: "_core.TactileFrame"
    world: "_core.World"


def grasp(object, x_cm, y_cm, angle_deg, force_n=15.0, settle_s=0.5, seed=0, sensor=None, scene="grasp"):
    """Grips `object` (a name from assets/objects or an object file) at the in-hand pose
    (x_cm, y_cm, angle_deg) with force_n, lets it settle for settle_s under gravity and returns a
    GraspResult; the same code and numbers as `tactus-headless grasp --object ... --seed ...`.
    Ranges as the CLI's: x_cm, y_cm -30 .. 30, angle_deg -360 .. 360, force_n 0.5 .. 200, settle_s 0 .. 10.
    sensor: None (the scene's; the grasp scene's is thesis-8x8) or a preset name / sensor file path, as
    Scene.with_sensor. scene: the scene whose gripper, table and sensor grip it (a tactus.Scene or a
    name/path; default "grasp"), as `grasp --scene`: e.g. "grasp-narrow" for the narrow gripper."""
    if not isinstance(object, str):
        raise TypeError(f"tactus.grasp: object must be an object name or path (str), got {type(object).__name__}")
    return GraspResult(**_core._grasp(object, x_cm, y_cm, angle_deg, force_n, settle_s, seed,
                                      None if sensor is None else str(sensor), scene))
