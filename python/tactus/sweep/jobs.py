"""One job on a Dask worker: a tactus-headless command run as a subprocess into a private attempt
folder, moved to DIR/jobs/<id>/ only when it has finished well. Imported by the workers, so it needs
nothing but the standard library."""

from __future__ import annotations

import datetime
import json
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time
from pathlib import Path
from typing import Any

from .spec import job_argv

ATTEMPTS = ".attempts"  # DIR/jobs/.attempts/<id>.<random>/: jobs in flight (or left by a dead worker)
RECORDS = "records"  # DIR/records/<id>.json: the result of a complete job, written by its worker
STDERR_TAIL_CHARS = 2000
BAD_INPUT = 2  # tactus-headless's exit status for input it refuses (headless/cli.cpp)


class JobFailed(RuntimeError):
    """The command exited with an error (Dask retries it, then reports it as failed)."""


def write_json_atomic(path: Path, data: Any, durable: bool = True) -> None:
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(data, f, sort_keys=True)
        f.write("\n")
        if durable:
            f.flush()
            os.fsync(f.fileno())
    os.replace(tmp, path)


def read_record(root: Path, jid: str) -> dict[str, Any] | None:
    """The record of a complete job: its record file says done and its folder is in place."""
    try:
        with open(root / RECORDS / f"{jid}.json", encoding="utf-8") as f:
            record = json.load(f)
    except (OSError, ValueError):
        return None
    if record.get("status") != "done" or not (root / "jobs" / jid).is_dir():
        return None
    return record


def key_figures(printed: Any) -> dict[str, float]:
    """The numbers of a command's --json object: its numeric fields, nested objects as dotted names
    (lists are left out: per-grasp or per-frame detail is in the job's files). For `learn`, each
    task's final mean reward, improvement and zero-feedback reward (per scene when there are several)."""
    figures: dict[str, float] = {}

    def walk(value: Any, prefix: str) -> None:
        if isinstance(value, dict):
            for k, v in value.items():
                walk(v, f"{prefix}{k}.")
        elif isinstance(value, (int, float)) and not isinstance(value, bool):
            figures[prefix[:-1]] = float(value)

    if not isinstance(printed, dict):
        return figures
    walk(printed, "")
    tasks = printed.get("tasks")
    if isinstance(tasks, list):
        for task in tasks:
            if not isinstance(task, dict) or not isinstance(task.get("sets"), list) or not task["sets"]:
                continue
            prefix = "" if len(tasks) == 1 else f"{task.get('scene', 'task')}."
            final = task["sets"][-1]
            if isinstance(final, dict) and isinstance(final.get("mean_reward"), (int, float)):
                figures[prefix + "final_mean_reward"] = float(final["mean_reward"])
            if isinstance(task.get("improvement"), (int, float)):
                figures[prefix + "improvement"] = float(task["improvement"])
            zero = task.get("zero_feedback")
            if isinstance(zero, dict) and isinstance(zero.get("mean_reward"), (int, float)):
                figures[prefix + "zero_feedback_mean_reward"] = float(zero["mean_reward"])
    return figures


def _worker_name() -> str:
    try:
        from distributed import get_worker

        return get_worker().address
    except (ImportError, ValueError):
        return f"{socket.gethostname()}:{os.getpid()}"


def _child_command(argv: list[str]) -> list[str]:
    # The command dies with the worker thread that started it (a killed worker leaves no orphan
    # that keeps a core busy); setpriv is util-linux's, on every Linux host; without it, plain.
    setpriv = shutil.which("setpriv")
    return [setpriv, "--pdeathsig", "KILL", "--", *argv] if setpriv else argv


def _tail(path: Path) -> str:
    try:
        with open(path, "rb") as f:
            f.seek(0, os.SEEK_END)
            f.seek(max(0, f.tell() - STDERR_TAIL_CHARS))
            return f.read().decode("utf-8", "replace").strip()
    except OSError:
        return ""


def _place(out_dir: Path, final: Path, root: Path, jid: str) -> dict[str, Any] | None:
    """Renames the finished attempt's folder to its job folder. Returns the existing record instead
    when another attempt of the same job got there first."""
    try:
        os.rename(out_dir, final)
        return None
    except OSError:
        existing = read_record(root, jid)
        if existing is not None:
            return existing
        shutil.rmtree(final, ignore_errors=True)  # a folder without its record: an attempt that died
        os.rename(out_dir, final)
        return None


def run_job(job: dict[str, Any], root: str, headless: str, cwd: str) -> dict[str, Any]:
    """Runs one job (a dict of spec.Job) and returns its record: done, or failed at once when the
    command refuses its input (exit status 2). Raises JobFailed for other failures (Dask retries)."""
    root_path = Path(root)
    jid = job["id"]
    final = root_path / "jobs" / jid
    existing = read_record(root_path, jid)
    if existing is not None:
        return existing
    attempts = root_path / "jobs" / ATTEMPTS
    attempts.mkdir(parents=True, exist_ok=True)
    (root_path / RECORDS).mkdir(exist_ok=True)
    attempt = Path(tempfile.mkdtemp(prefix=f"{jid}.", dir=attempts))
    worker = _worker_name()
    started = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    write_json_atomic(attempt / "attempt.json",
                      {"id": jid, "host": socket.gethostname(), "pid": os.getpid(), "worker": worker,
                       "started": started}, durable=False)  # for `status` and tests only
    out_dir = attempt / "out"
    out_dir.mkdir()
    out_path = None if job["out"] is None else str(out_dir / job["out"]) if job["out"] else str(out_dir)
    argv = [headless, *job_argv(job, out_path)]
    t0 = time.monotonic()
    with open(attempt / "stdout", "wb") as out, open(attempt / "stderr", "wb") as err:
        proc = subprocess.Popen(_child_command(argv), stdin=subprocess.DEVNULL, stdout=out, stderr=err, cwd=cwd)
        try:
            _, status, usage = os.wait4(proc.pid, 0)
        except BaseException:
            proc.kill()
            proc.wait()
            raise
        proc.returncode = os.waitstatus_to_exitcode(status)
    wall_s = time.monotonic() - t0
    if proc.returncode != 0:
        tail = _tail(attempt / "stderr")
        shutil.rmtree(attempt, ignore_errors=True)
        how = (f"killed by signal {signal.Signals(-proc.returncode).name}" if proc.returncode < 0
               else f"exit status {proc.returncode}")
        error = f"tactus-headless {job['kind']} ({how}) on {worker}: {tail}"
        if proc.returncode == BAD_INPUT:
            # The command refused its input (a value out of range, a skill that cannot learn in this
            # scene): the same seed and options fail the same way again, so no retry.
            return {"id": jid, "kind": job["kind"], "options": job["options"], "grid": job["grid"],
                    "status": "failed", "attempts": 1, "error": f"JobFailed: {error}", "worker": worker,
                    "wall_s": round(wall_s, 6), "cpu_s": round(usage.ru_utime + usage.ru_stime, 6)}
        raise JobFailed(error)  # anything else (a crash, a full disk, a signal) may pass on another try
    printed: Any = None
    if job["json"]:
        try:
            printed = json.loads((attempt / "stdout").read_text(encoding="utf-8"))
        except ValueError as e:
            shutil.rmtree(attempt, ignore_errors=True)
            raise JobFailed(f"tactus-headless {job['kind']} printed no JSON object on {worker}: {e}") from None
    record = {
        "id": jid,
        "kind": job["kind"],
        "options": job["options"],
        "grid": job["grid"],
        "status": "done",
        "wall_s": round(wall_s, 6),
        "cpu_s": round(usage.ru_utime + usage.ru_stime, 6),
        "worker": worker,
        "host": socket.gethostname(),
        "started": started,
        "figures": key_figures(printed),
    }
    earlier = _place(out_dir, final, root_path, jid)
    if earlier is not None:
        shutil.rmtree(attempt, ignore_errors=True)
        return earlier
    write_json_atomic(root_path / RECORDS / f"{jid}.json", record)
    shutil.rmtree(attempt, ignore_errors=True)
    return record
