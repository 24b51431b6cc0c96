"""Finding tactus-headless and reading what its commands accept.

The option table comes from the binary's own --help, so a sweep file is checked against exactly the
commands and options of the build that will run its jobs (no second copy of the table to drift).
"""

from __future__ import annotations

import dataclasses
import functools
import os
import re
import shutil
import subprocess
from pathlib import Path

from .errors import SweepError

BINARY = "tactus-headless"


def find_headless(explicit: str | None = None) -> str:
    """The tactus-headless to run: --headless PATH, else $TACTUS_HEADLESS, else the build's binary
    next to the package (build/release/python/tactus -> build/release/tactus-headless), else PATH."""
    for source, value in (("--headless", explicit), ("TACTUS_HEADLESS", os.environ.get("TACTUS_HEADLESS"))):
        if value:
            path = Path(value).expanduser()
            if not (path.is_file() and os.access(path, os.X_OK)):
                raise SweepError(f"{source}: '{value}' is not an executable file (a tactus-headless binary)")
            return str(path.resolve())
    package_root = Path(__file__).resolve().parents[2]  # .../python (the folder holding tactus/)
    for candidate in (package_root.parent / BINARY, package_root.parent / "build" / "release" / BINARY):
        if candidate.is_file() and os.access(candidate, os.X_OK):
            return str(candidate)
    on_path = shutil.which(BINARY)
    if on_path:
        return str(Path(on_path).resolve())
    raise SweepError(
        f"cannot find {BINARY}: give --headless PATH or set TACTUS_HEADLESS "
        f"(looked next to the package in {package_root.parent} and on PATH)"
    )


@dataclasses.dataclass(frozen=True)
class Option:
    name: str  # without the dashes: "offset-cm"
    value: str  # placeholder from --help ("N", "DIR", "FILE.csv"); "" for a switch
    repeatable: bool

    @property
    def is_switch(self) -> bool:
        return self.value == ""


@dataclasses.dataclass(frozen=True)
class CommandInfo:
    name: str  # "grasps", "reproduce localization"
    options: dict[str, Option]

    def allowed(self) -> str:
        return ", ".join(sorted(self.options)) or "(none)"


def _run_help(headless: str, words: list[str]) -> str:
    try:
        done = subprocess.run([headless, *words, "--help"], capture_output=True, text=True, timeout=60,
                              stdin=subprocess.DEVNULL)
    except OSError as e:
        raise SweepError(f"cannot run {headless}: {e}") from e
    if done.returncode != 0:
        raise SweepError(f"'{headless} {' '.join(words)} --help' failed (exit {done.returncode}): "
                         f"{done.stderr.strip()[-500:]}")
    return done.stdout


@functools.lru_cache(maxsize=8)
def command_names(headless: str) -> tuple[str, ...]:
    """Command names as `tactus-headless --help` lists them (two-word ones included)."""
    text = _run_help(headless, [])
    names = []
    in_list = False
    for line in text.splitlines():
        if line.strip() == "commands:":
            in_list = True
            continue
        if in_list and line.startswith("  ") and line.strip():
            # "  name<two or more spaces>summary"; a name may be two words separated by one space.
            names.append(re.split(r"\s{2,}", line.strip(), maxsplit=1)[0])
    if not names:
        raise SweepError(f"'{headless} --help' lists no commands: is it a tactus-headless binary?")
    return tuple(names)


_FLAG = re.compile(r"^  --([a-z0-9][a-z0-9-]*)")
_HELP_COLUMN = 26  # help_text() in headless/cli.cpp pads "  --flag VALUE" to 26 characters


def parse_option_line(line: str) -> Option | None:
    """One line of a command's option list: "  --flag VALUE<padding>help" or "  --switch<padding>help"."""
    m = _FLAG.match(line)
    if not m:
        return None
    rest = line[m.end():]
    value = ""
    if rest.startswith(" ") and not rest.startswith("  "):
        token = rest[1:].split(" ", 1)[0]
        # A word right after one space is the value, unless it starts the help column (a flag
        # exactly as wide as the padded column, followed by its help).
        if m.end() + 1 < _HELP_COLUMN or rest[1 + len(token):].startswith("  "):
            value = token
    return Option(m.group(1), value, line.rstrip().endswith("(repeatable)"))


@functools.lru_cache(maxsize=64)
def command_info(headless: str, kind: str) -> CommandInfo:
    names = command_names(headless)
    if kind not in names:
        raise SweepError(f"unknown kind '{kind}': allowed kinds are the tactus-headless commands: "
                         + ", ".join(names))
    text = _run_help(headless, kind.split())
    options: dict[str, Option] = {}
    in_options = False
    for line in text.splitlines():
        if line.strip() == "options:":
            in_options = True
            continue
        if not in_options:
            continue
        opt = parse_option_line(line)
        if opt is not None and opt.name != "help":
            options[opt.name] = opt
    return CommandInfo(kind, options)
