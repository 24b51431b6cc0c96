"""The output folder of a sweep, read and written by the client (the one process that appends to
results.jsonl, so lines from many hosts never interleave).

DIR/sweep.json        the jobs of the last `run` (kind, options, grid point of each)
DIR/results.jsonl     one line per finished job, appended as jobs finish; the last line of an id wins
DIR/jobs/<id>/        the files of a complete job, exactly those the command writes
DIR/jobs/.attempts/   jobs in flight, and what killed workers left (removed by the next run)
DIR/records/<id>.json a complete job's line, written by its worker before the client appends it
DIR/client.json       the running client's host, pid and heartbeat (for `status`)
"""

from __future__ import annotations

import fcntl
import json
import os
import shutil
import socket
import threading
import time
from pathlib import Path
from typing import Any, Iterator

from .errors import SweepError
from .jobs import ATTEMPTS, RECORDS, read_record, write_json_atomic

RESULTS = "results.jsonl"
HEARTBEAT_S = 5.0
HEARTBEAT_STALE_S = 30.0


def read_results(root: Path) -> Iterator[dict[str, Any]]:
    """Lines of results.jsonl; a last line cut short by a crash of the client is skipped."""
    try:
        f = open(root / RESULTS, encoding="utf-8")
    except FileNotFoundError:
        return
    with f:
        for line in f:
            if not line.endswith("\n"):
                break
            try:
                yield json.loads(line)
            except ValueError:
                continue


def latest_by_id(root: Path) -> dict[str, dict[str, Any]]:
    latest: dict[str, dict[str, Any]] = {}
    for record in read_results(root):
        if isinstance(record, dict) and isinstance(record.get("id"), str):
            latest[record["id"]] = record
    return latest


def done_ids(root: Path) -> set[str]:
    """Jobs whose results are complete: their last line says done and their folder is in place."""
    return {jid for jid, r in latest_by_id(root).items()
            if r.get("status") == "done" and (root / "jobs" / jid).is_dir()}


class Results:
    """Appends lines to results.jsonl, one write and flush per line, never a second done line of an id."""

    def __init__(self, root: Path):
        self.root = root
        self.done = done_ids(root)
        self._repair_cut_line()
        self._file = open(root / RESULTS, "a", encoding="utf-8")

    def _repair_cut_line(self) -> None:
        # A client killed mid-write leaves a line without its newline; the next line must not be glued to it.
        path = self.root / RESULTS
        if path.exists() and path.stat().st_size > 0:
            with open(path, "rb+") as f:
                f.seek(-1, os.SEEK_END)
                if f.read(1) != b"\n":
                    f.write(b"\n")

    def append(self, record: dict[str, Any]) -> bool:
        if record.get("status") == "done":
            if record["id"] in self.done:
                return False
            self.done.add(record["id"])
        self._file.write(json.dumps(record, sort_keys=True) + "\n")
        self._file.flush()
        os.fsync(self._file.fileno())
        return True

    def close(self) -> None:
        self._file.close()


class OutputFolder:
    """Holds DIR for one client: a lock (two clients on one folder would run jobs twice) and a heartbeat."""

    def __init__(self, root: Path):
        self.root = root
        try:
            root.mkdir(parents=True, exist_ok=True)
            (root / "jobs").mkdir(exist_ok=True)
            (root / RECORDS).mkdir(exist_ok=True)
        except OSError as e:
            raise SweepError(f"--out: cannot create folder '{root}': {e.strerror}") from None
        self._lock = open(root / ".lock", "w")
        try:
            fcntl.flock(self._lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            self._lock.close()
            raise SweepError(f"--out: another tactus.sweep client is running on '{root}'") from None
        self._stop = threading.Event()
        self._beat = threading.Thread(target=self._heartbeat, name="tactus-sweep-heartbeat", daemon=True)

    def _write_client(self) -> None:
        write_json_atomic(self.root / "client.json",
                          {"host": socket.gethostname(), "pid": os.getpid(), "updated": time.time()}, durable=False)

    def _heartbeat(self) -> None:
        while not self._stop.wait(HEARTBEAT_S):
            try:
                self._write_client()
            except OSError:
                pass

    def start(self) -> None:
        self._write_client()
        self._beat.start()

    def remove_stale_attempts(self) -> None:
        """Attempts left by killed workers, once every job is complete: one still running for a killed
        client can only fail now (its folder is gone), and its job is complete already."""
        shutil.rmtree(self.root / "jobs" / ATTEMPTS, ignore_errors=True)

    def recover(self, results: Results, ids: set[str]) -> int:
        """Jobs that completed while no client was there to log them (the client was killed): their
        worker's record is in place, so their line is appended now and they are not run again."""
        recovered = 0
        for jid in sorted(ids - results.done):
            record = read_record(self.root, jid)
            if record is not None and results.append(record):
                recovered += 1
        return recovered

    def close(self) -> None:
        self._stop.set()
        if self._beat.is_alive():
            self._beat.join()
        try:
            (self.root / "client.json").unlink()
        except OSError:
            pass
        self._lock.close()


def _client_alive(root: Path) -> bool:
    try:
        client = json.loads((root / "client.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return False
    if client.get("host") == socket.gethostname():
        try:
            os.kill(int(client["pid"]), 0)
            return True
        except (OSError, ValueError, KeyError):
            return False
    return time.time() - float(client.get("updated", 0)) < HEARTBEAT_STALE_S


def status(root: Path) -> dict[str, Any]:
    """Counts of the last run's jobs: done, running, failed and left (never started or to rerun)."""
    root = Path(root)
    try:
        sweep = json.loads((root / "sweep.json").read_text(encoding="utf-8"))
        ids = [j["id"] for j in sweep["jobs"]]
    except FileNotFoundError:
        raise SweepError(f"'{root}' is no sweep output folder (no sweep.json: `run SPEC --out {root}` makes one)") from None
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise SweepError(f"'{root / 'sweep.json'}' is unreadable: {e}") from None
    latest = latest_by_id(root)
    complete = done_ids(root)
    done = [j for j in ids if j in complete]
    failed = [j for j in ids if j not in complete and latest.get(j, {}).get("status") == "failed"]
    running: set[str] = set()
    live = _client_alive(root)
    if live:
        try:
            for entry in (root / "jobs" / ATTEMPTS).iterdir():
                running.add(entry.name.split(".", 1)[0])
        except OSError:
            pass
    running &= set(ids) - set(done)
    failed = [j for j in failed if j not in running]  # a failed job that is being rerun counts as running
    return {
        "total": len(ids),
        "done": len(done),
        "running": len(running),
        "failed": len(failed),
        "left": len(ids) - len(done) - len(failed) - len(running),
        "client_running": live,
        "kind": sweep.get("kind"),
        "failed_ids": failed,
    }
