"""tactus.skill: build a skill from demonstrations (`tactus-headless skill build`) and read skill files.

    report = tactus.skill.build("demos/", "skill.json", components=2, phases=3)
    skill = tactus.skill.load("skill.json")
"""
import os

from ._core.skill import Skill, load
from . import _core

__all__ = ["Skill", "build", "load"]


def build(demos_dir, out, components=2, phases=3, kernels=50, align="true-pose", localization_model=None,
          allow_incomplete=False, figures=True, seed=0):
    """Builds a skill from the recordings (*.jsonl) of demos_dir and writes it to `out`, exactly as
    `tactus-headless skill build --demos DIR --out SKILL` (same code, same file bytes, same figures
    <out stem>_fig3_1.png and _fig3_2.png unless figures=False). Returns the dict the CLI prints with
    --json. Ranges as the CLI's: components 1 .. 8, phases 1 .. 6, kernels 5 .. 200; align
    'true-pose', 'voting' (needs localization_model) or 'none'. Recordings that say they did not run to
    their end are refused (ValueError naming each) unless allow_incomplete. The work runs without the GIL."""
    return _core.skill._build(os.fspath(demos_dir), os.fspath(out), components, phases, kernels, align,
                              None if localization_model is None else os.fspath(localization_model), allow_incomplete,
                              figures, seed)
