"""The client of a sweep: checks the sweep file, connects to (or starts) a Dask cluster, submits the
jobs that are not complete yet and logs each one as it finishes."""

from __future__ import annotations

import contextlib
import dataclasses
import datetime
import logging
import os
import shlex
import sys
import time
from pathlib import Path
from typing import Any, Iterator, TextIO

from . import jobs as jobs_module
from . import spec as spec_module
from .errors import SweepError
from .headless import find_headless
from .spec import Sweep, load_sweep
from .store import OutputFolder, Results

PACKAGE_PARENT = Path(__file__).resolve().parents[2]  # the folder holding tactus/ (PYTHONPATH entry)



@dataclasses.dataclass
class SlurmOptions:
    workers: int = 2
    partition: str | None = None
    time: str = "01:00:00"
    memory: str = "2GB"
    python: str | None = None  # the workers' interpreter (default: this one, on the shared folder)


def slurm_cluster(options: SlurmOptions, headless: str):
    """A dask_jobqueue.SLURMCluster of single-threaded workers, one Slurm job per worker (not scaled yet:
    job_script() shows what sbatch would get)."""
    from dask_jobqueue import SLURMCluster

    kwargs: dict[str, Any] = dict(
        cores=1, processes=1, memory=options.memory, walltime=options.time,
        job_name="tactus-sweep",  # cores=1, processes=1: `--nthreads 1`, one job's command at a time
        # The workers import tactus.sweep (Dask unpickles the job function there) from the shared build.
        job_script_prologue=[f"export TACTUS_HEADLESS={shlex.quote(headless)}",
                             f"export PYTHONPATH={shlex.quote(str(PACKAGE_PARENT))}${{PYTHONPATH:+:$PYTHONPATH}}"],
    )
    if options.partition:
        kwargs["queue"] = options.partition
    if options.python:
        kwargs["python"] = options.python
    return SLURMCluster(**kwargs)


def check_cluster_choice(*, scheduler_file: str | None, address: str | None, local_workers: int | None,
                         slurm: SlurmOptions | None) -> None:
    chosen = [name for name, v in (("--scheduler-file", scheduler_file), ("--address", address),
                                   ("--local-workers", local_workers), ("--slurm", slurm)) if v is not None]
    if len(chosen) > 1:
        raise SweepError(f"give one of --scheduler-file, --address, --local-workers, --slurm (got {', '.join(chosen)})")
    if scheduler_file is not None and not Path(scheduler_file).is_file():
        raise SweepError(f"--scheduler-file: '{scheduler_file}' does not exist (dask scheduler --scheduler-file writes it)")
    if local_workers is not None and (isinstance(local_workers, bool) or not isinstance(local_workers, int)
                                      or local_workers < 1):
        raise SweepError(f"--local-workers: {local_workers!r} is not allowed; give an integer 1 or more")


def _reach(make_client, what: str):
    try:
        return make_client()
    except (OSError, TimeoutError, ValueError) as e:
        raise SweepError(f"{what}: cannot reach the Dask scheduler: {e}") from None


@contextlib.contextmanager
def connect(*, scheduler_file: str | None, address: str | None, local_workers: int | None,
            slurm: SlurmOptions | None, headless: str) -> Iterator[Any]:
    from distributed import Client, LocalCluster

    check_cluster_choice(scheduler_file=scheduler_file, address=address, local_workers=local_workers, slurm=slurm)
    if scheduler_file is not None:
        client = _reach(lambda: Client(scheduler_file=scheduler_file, timeout="30s"), f"--scheduler-file {scheduler_file}")
        with client:
            yield client
    elif address is not None:
        client = _reach(lambda: Client(address, timeout="30s"), f"--address {address}")
        with client:
            yield client
    elif slurm is not None:
        with slurm_cluster(slurm, headless) as cluster:
            cluster.scale(jobs=slurm.workers)
            with Client(cluster) as client:
                yield client
    else:
        n = local_workers if local_workers is not None else (os.cpu_count() or 1)
        # The workers' own log lines (a failed job's traceback) would break up the progress line; a
        # failed job's error is in results.jsonl.
        with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                          dashboard_address=None, silence_logs=logging.CRITICAL) as cluster, \
                Client(cluster) as client:
            yield client


class Progress:
    """One line on stderr: jobs done / total, failures, estimated time left (rewritten in place on a
    terminal, one line per finished job otherwise)."""

    def __init__(self, total: int, before: int, stream: TextIO | None):
        self.total, self.before, self.stream = total, before, stream
        self.done = self.failed = 0
        self.t0 = time.monotonic()
        self.tty = bool(stream is not None and stream.isatty())

    def line(self) -> str:
        finished = self.done + self.failed
        left = self.total - self.before - finished
        elapsed = time.monotonic() - self.t0
        eta = f", about {elapsed / finished * left:.0f} s left" if finished and left else ""
        return (f"sweep: {self.before + self.done}/{self.total} done, {self.failed} failed"
                f"{eta} ({elapsed:.0f} s)")

    def show(self, final: bool = False) -> None:
        if self.stream is None:
            return
        if self.tty:
            self.stream.write("\r" + self.line() + ("\n" if final else ""))
        else:
            self.stream.write(self.line() + "\n")
        self.stream.flush()


def _now() -> str:
    return datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")


def _failed_record(job: spec_module.Job, error: BaseException, attempts: int) -> dict[str, Any]:
    return {"id": job.id, "kind": job.kind, "options": job.options, "grid": job.grid, "status": "failed",
            "attempts": attempts, "error": f"{type(error).__name__}: {error}", "finished": _now()}


def run(spec: str | os.PathLike, out: str | os.PathLike, *, scheduler_file: str | None = None,
        address: str | None = None, local_workers: int | None = None, slurm: SlurmOptions | None = None,
        headless: str | None = None, retries: int = 2, progress: TextIO | None = sys.stderr) -> dict[str, Any]:
    """Runs the jobs of sweep file `spec` that `out` does not hold complete yet. Returns the counts
    {"total", "skipped", "ran", "done", "failed", "jobs_s"} (jobs_s: from the first job submitted to the
    last one logged, without the cluster's start). Raises SweepError (a ValueError) on bad input,
    before any job starts."""
    if not isinstance(retries, int) or isinstance(retries, bool) or retries < 0:
        raise SweepError(f"retries: {retries!r} is not allowed; give an integer 0 or more")
    check_cluster_choice(scheduler_file=scheduler_file, address=address, local_workers=local_workers, slurm=slurm)
    binary = find_headless(headless)
    sweep: Sweep = load_sweep(spec, binary)
    root = Path(out).resolve()
    folder = OutputFolder(root)
    try:
        return _run_locked(sweep, folder, binary, retries, progress, scheduler_file=scheduler_file,
                           address=address, local_workers=local_workers, slurm=slurm)
    finally:
        folder.close()


def _run_locked(sweep: Sweep, folder: OutputFolder, binary: str, retries: int, progress: TextIO | None,
                **cluster: Any) -> dict[str, Any]:
    root = folder.root
    jobs_module.write_json_atomic(root / "sweep.json", {
        "spec": str(Path(sweep.path).resolve()), "kind": sweep.kind, "grid": list(sweep.grid_names),
        "headless": binary, "jobs": [j.to_dict() for j in sweep.jobs]})
    results = Results(root)
    try:
        ids = {j.id for j in sweep.jobs}
        folder.recover(results, ids)
        todo = [j for j in sweep.jobs if j.id not in results.done]
        before = len(sweep.jobs) - len(todo)
        counts: dict[str, Any] = {"total": len(sweep.jobs), "skipped": before, "ran": 0, "done": 0, "failed": 0,
                                  "jobs_s": 0.0}
        if not todo:
            folder.remove_stale_attempts()
            if progress is not None:
                progress.write(f"sweep: all {len(sweep.jobs)} jobs are complete in {root}; nothing to run\n")
            return counts
        folder.start()
        with connect(headless=binary, **cluster) as client:
            bar = Progress(len(sweep.jobs), before, progress)
            from distributed import as_completed

            cwd = os.getcwd()
            t0 = time.monotonic()
            # The key is the job id: a job still running for a client that was killed is joined,
            # not started a second time.
            futures = [client.submit(jobs_module.run_job, job.to_dict(), str(root), binary, cwd,
                                     key=f"tactus-job-{job.id}", retries=retries, pure=False)
                       for job in todo]
            job_of = {fut.key: job for fut, job in zip(futures, todo)}
            bar.show()
            for fut in as_completed(futures):
                job = job_of[fut.key]
                counts["ran"] += 1
                if fut.status == "finished":
                    record = dict(fut.result(), finished=_now())
                    results.append(record)
                    ok = record["status"] == "done"
                    counts["done" if ok else "failed"] += 1
                    if ok:
                        bar.done += 1
                    else:
                        bar.failed += 1
                else:
                    try:
                        error = fut.exception()
                    except (KeyboardInterrupt, SystemExit):
                        raise
                    except BaseException as e:  # cancelled (the scheduler lost it): no exception to fetch
                        error = e
                    results.append(_failed_record(job, error, retries + 1))
                    counts["failed"] += 1
                    bar.failed += 1
                fut.release()
                bar.show(final=counts["ran"] == len(todo))
            counts["jobs_s"] = time.monotonic() - t0
        if counts["failed"] == 0:
            folder.remove_stale_attempts()
        return counts
    finally:
        results.close()

