"""Sweep files: a tactus-headless command (kind), its fixed options and a grid whose product is the
set of jobs. Everything here is checked before any job starts."""

from __future__ import annotations

import dataclasses
import hashlib
import itertools
import json
import math
import re
import tomllib
from pathlib import Path
from typing import Any

from .errors import SweepError
from .headless import CommandInfo, command_info

# Options the sweep itself sets on every job: --out (the job's folder) and --json (its key figures).
SET_BY_SWEEP = ("out", "json")
MAX_JOBS = 100_000
ID_LENGTH = 12  # hex digits of SHA-256: collisions stay unlikely far past MAX_JOBS jobs

# Commands whose --out is a file with no extension in its --help placeholder ("FILE", "MODEL"):
# the file a job writes is named after the command with the extension of its format.
_OUT_EXTENSION = {"grasps": ".jsonl", "localize synth": ".jsonl", "localize fit": ".json", "skill build": ".json"}

_INT_RANGE = re.compile(r"^\s*([+-]?\d+)\s*\.\.\s*([+-]?\d+)\s*$")
_NUMBER = r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
_STEP_RANGE = re.compile(rf"^\s*({_NUMBER})\s*\.\.\s*({_NUMBER})\s+step\s+({_NUMBER})\s*$")


@dataclasses.dataclass(frozen=True)
class Job:
    id: str
    kind: str
    options: dict[str, Any]  # option name -> command-line text, a list of texts (repeatable) or True (switch)
    grid: dict[str, Any]  # the grid point of this job (name -> its value as in options)
    out: str | None  # --out inside the job's folder: "" the folder, a file name, None: no --out
    json: bool  # the command has --json (its printed object gives the key figures)

    def to_dict(self) -> dict[str, Any]:
        return {"id": self.id, "kind": self.kind, "options": self.options, "grid": self.grid,
                "out": self.out, "json": self.json}


@dataclasses.dataclass(frozen=True)
class Sweep:
    path: str
    kind: str
    command: CommandInfo
    grid_names: tuple[str, ...]
    jobs: tuple[Job, ...]


def out_target(command: CommandInfo) -> str | None:
    """Where a job's --out points inside its folder: "" for the folder itself (--out DIR), a file
    name (--out FILE), or None when the command has no --out."""
    opt = command.options.get("out")
    if opt is None:
        return None
    if opt.value == "DIR":
        return ""
    stem = command.name.replace(" ", "-")
    suffix = Path(opt.value).suffix if "." in opt.value else _OUT_EXTENSION.get(command.name, "")
    return stem + suffix


def job_id(kind: str, options: dict[str, Any]) -> str:
    """A short hash of the job's full configuration (canonical JSON of kind and options), so the same
    job always lands in the same folder whatever the order of the sweep file's keys."""
    canonical = json.dumps({"kind": kind, "options": options}, sort_keys=True, separators=(",", ":"),
                           ensure_ascii=False)
    return hashlib.sha256(canonical.encode("utf-8")).hexdigest()[:ID_LENGTH]


def parse_range(text: str, where: str) -> list[Any] | None:
    """"A..B" (integers, both ends included) or "A..B step S" (numbers); None if text is no range."""
    m = _INT_RANGE.match(text)
    if m:
        lo, hi = int(m.group(1)), int(m.group(2))
        if hi < lo:
            raise SweepError(f"{where}: range '{text}' is empty (its end is below its start)")
        if hi - lo + 1 > MAX_JOBS:
            raise SweepError(f"{where}: range '{text}' has {hi - lo + 1} values; at most {MAX_JOBS}")
        return list(range(lo, hi + 1))
    m = _STEP_RANGE.match(text)
    if m:
        lo, hi, step = (float(g) for g in m.groups())
        if step <= 0 or hi < lo:
            raise SweepError(f"{where}: range '{text}' needs a positive step and an end not below its start")
        count = math.floor((hi - lo) / step + 1e-9) + 1
        if count > MAX_JOBS:
            raise SweepError(f"{where}: range '{text}' has {count} values; at most {MAX_JOBS}")
        # Round away the binary error of lo + k*step so 0.1 .. 0.3 step 0.1 gives 0.3, not 0.30000000000000004.
        return [float(f"{lo + k * step:.12g}") for k in range(count)]
    if ".." in text:
        raise SweepError(f"{where}: '{text}' is not a range; allowed: \"A..B\" (integers) or \"A..B step S\"")
    return None


def _scalar_text(value: Any, where: str) -> str:
    if isinstance(value, bool):
        raise SweepError(f"{where}: true/false is only for switches (options without a value)")
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise SweepError(f"{where}: {value} is not a finite number")
        return repr(value)
    if isinstance(value, str):
        if value == "":
            raise SweepError(f"{where}: empty text")
        return value
    raise SweepError(f"{where}: {type(value).__name__} values are not allowed; use a number or a text")


def option_value(command: CommandInfo, name: str, value: Any, where: str) -> Any:
    """The command-line form of one option's value, checked against the command's option table."""
    if name in SET_BY_SWEEP:
        raise SweepError(f"{where}: '{name}' is set by the sweep on every job (--out is the job's folder, "
                         "--json gives its key figures); remove it")
    opt = command.options.get(name)
    if opt is None:
        raise SweepError(f"{where}: unknown option '{name}' of tactus-headless {command.name}; "
                         f"allowed: {', '.join(n for n in command.options if n not in SET_BY_SWEEP)}")
    if opt.is_switch:
        if not isinstance(value, bool):
            raise SweepError(f"{where}: '{name}' is a switch: give true or false")
        return value
    if isinstance(value, list):
        if not opt.repeatable:
            raise SweepError(f"{where}: '{name}' takes one value ({opt.value}), not a list")
        if not value:
            raise SweepError(f"{where}: empty list")
        return [_scalar_text(v, where) for v in value]
    return _scalar_text(value, where)


def _grid_values(name: str, value: Any, where: str) -> list[Any]:
    if isinstance(value, list):
        if not value:
            raise SweepError(f"{where}: empty list gives no jobs")
        return value
    if isinstance(value, str):
        expanded = parse_range(value, where)
        if expanded is not None:
            return expanded
    return [value]


def load_sweep(path: str | Path, headless: str) -> Sweep:
    path = Path(path)
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except FileNotFoundError:
        raise SweepError(f"sweep file '{path}' does not exist") from None
    except OSError as e:
        raise SweepError(f"sweep file '{path}': {e.strerror}") from None
    except tomllib.TOMLDecodeError as e:
        raise SweepError(f"sweep file '{path}' is not valid TOML: {e}") from None
    return sweep_from_dict(data, headless, str(path))


def sweep_from_dict(data: dict[str, Any], headless: str, origin: str = "sweep") -> Sweep:
    unknown = sorted(set(data) - {"kind", "options", "grid"})
    if unknown:
        raise SweepError(f"{origin}: unknown key '{unknown[0]}'; allowed: kind, options, grid")
    kind = data.get("kind")
    if not isinstance(kind, str) or not kind.strip():
        raise SweepError(f"{origin}: 'kind' must name a tactus-headless command, e.g. kind = \"grasps\"")
    kind = " ".join(kind.split())
    try:
        command = command_info(headless, kind)
    except SweepError as e:
        raise SweepError(f"{origin}: {e}") from None
    fixed_raw = data.get("options", {})
    grid_raw = data.get("grid", {})
    for key, table in (("options", fixed_raw), ("grid", grid_raw)):
        if not isinstance(table, dict):
            raise SweepError(f"{origin}: [{key}] must be a table")
    fixed = {name: option_value(command, name, v, f"{origin}: [options] {name}") for name, v in fixed_raw.items()}
    grid: dict[str, list[Any]] = {}
    for name, raw in grid_raw.items():
        where = f"{origin}: [grid] {name}"
        if name in fixed:
            raise SweepError(f"{where}: also given in [options]; give it in one place")
        grid[name] = [option_value(command, name, v, where) for v in _grid_values(name, raw, where)]
    if "threads" in command.options and "threads" not in fixed and "threads" not in grid:
        fixed["threads"] = "1"  # one job per worker process: a job's own threads would share its core
    count = math.prod(len(v) for v in grid.values())
    if count > MAX_JOBS:
        raise SweepError(f"{origin}: the grid has {count} jobs; at most {MAX_JOBS}")
    order = list(command.options)
    jobs: list[Job] = []
    seen: set[str] = set()
    names = list(grid)
    for point in itertools.product(*(grid[n] for n in names)):
        options = dict(fixed)
        options.update(zip(names, point))
        options = {n: options[n] for n in order if n in options and options[n] is not False}
        jid = job_id(kind, options)
        if jid in seen:  # equal grid values ("1" and 1): one job
            continue
        seen.add(jid)
        jobs.append(Job(jid, kind, options, dict(zip(names, point)), out_target(command), "json" in command.options))
    return Sweep(origin, kind, command, tuple(names), tuple(jobs))


def job_argv(job: Job | dict[str, Any], out_path: str | None) -> list[str]:
    """The command line (after the binary) of a job whose --out is out_path."""
    d = job.to_dict() if isinstance(job, Job) else job
    argv = d["kind"].split()
    for name, value in d["options"].items():
        if value is True:
            argv.append("--" + name)
        elif isinstance(value, list):
            for v in value:
                argv += ["--" + name, v]
        else:
            argv += ["--" + name, value]
    if out_path is not None:
        argv += ["--out", out_path]
    if d["json"]:
        argv.append("--json")
    return argv
