"""Shared helpers of the Python tests: the CLI binary (ctest passes TACTUS_HEADLESS_BIN) and a runner."""
import json
import os
import subprocess

import pytest

HEADLESS = os.environ.get("TACTUS_HEADLESS_BIN", "")


def run_cli(*args, expect=0):
    """Runs tactus-headless with args; returns (stdout, stderr). Asserts the exit status."""
    if not HEADLESS or not os.path.exists(HEADLESS):
        pytest.skip("TACTUS_HEADLESS_BIN is not set (ctest sets it); cannot compare with the CLI")
    p = subprocess.run([HEADLESS, *map(str, args)], capture_output=True, text=True)
    assert p.returncode == expect, f"exit {p.returncode}: {p.stderr}"
    return p.stdout, p.stderr


def cli_json(*args):
    out, _ = run_cli(*args, "--json")
    return json.loads(out)


def cli_error(*args):
    """The message of a failing CLI call (exit status 2), without the 'error: ' prefix."""
    _, err = run_cli(*args, expect=2)
    return err.strip().removeprefix("error: ")
