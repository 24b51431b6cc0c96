"""tactus.sweep on a real Dask cluster on 127.0.0.1: a `dask scheduler` process and two `dask worker`
processes started here; one worker is SIGKILLed while it runs a job. Every process started here is
killed by the fixtures' finalizers, also when a test fails."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import tactus.sweep
from tactus.sweep.jobs import ATTEMPTS

from test_sweep import HEADLESS, sweep_cli, write

PACKAGE_PARENT = str(Path(tactus.sweep.__file__).resolve().parents[2])
DASK = str(Path(sys.executable).with_name("dask"))
SEEDS = [1, 2, 3, 4, 5]
SPEC = 'kind = "grasps"\n[options]\nobject = "hammer"\ncount = 4\n[grid]\nseed = "1..5"\n'


def wait_for(predicate, timeout_s, what):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.1)
    pytest.fail(f"timed out after {timeout_s} s waiting for {what}")


class Processes:
    def __init__(self, folder: Path):
        self.folder = folder
        self.started: list[subprocess.Popen] = []

    def start(self, name, argv):
        env = dict(os.environ, PYTHONPATH=PACKAGE_PARENT, TACTUS_HEADLESS=HEADLESS)
        log = open(self.folder / f"{name}.log", "wb")
        p = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env,
                             cwd=self.folder)
        log.close()
        self.started.append(p)
        return p

    def kill_all(self):
        for p in self.started:
            if p.poll() is None:
                p.kill()
            p.wait()


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    folder = tmp_path_factory.mktemp("cluster")
    procs = Processes(folder)
    try:
        scheduler_file = folder / "scheduler.json"
        procs.start("scheduler", [DASK, "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                                  "--scheduler-file", str(scheduler_file)])
        wait_for(scheduler_file.exists, 60, "the scheduler file")
        workers = [procs.start(f"worker{i}", [DASK, "worker", "--scheduler-file", str(scheduler_file),
                                              "--nthreads", "1", "--no-nanny", "--host", "127.0.0.1",
                                              "--no-dashboard", "--name", f"w{i}"])
                   for i in range(2)]
        from distributed import Client

        with Client(scheduler_file=str(scheduler_file), timeout="30s") as client:
            client.wait_for_workers(2, timeout=60)
            address = {w["name"]: a for a, w in client.scheduler_info()["workers"].items()}
        yield {"scheduler_file": scheduler_file, "workers": workers, "address": address, "folder": folder}
    finally:
        procs.kill_all()


def attempts_on(out: Path, pid: int):
    """Jobs in flight on the worker process pid (their attempt.json names it)."""
    found = []
    for entry in (out / "jobs" / ATTEMPTS).glob("*/attempt.json"):
        try:
            attempt = json.loads(entry.read_text())
        except (OSError, ValueError):
            continue
        if attempt["pid"] == pid:
            found.append(entry.parent)
    return found


def commands_in(folder: Path):
    """Live processes whose command line mentions folder (orphans of a killed worker would)."""
    found = []
    for proc in Path("/proc").iterdir():
        if proc.name.isdigit():
            try:
                cmdline = (proc / "cmdline").read_bytes()
            except OSError:
                continue
            if str(folder).encode() in cmdline:
                found.append(proc.name)
    return found


@pytest.fixture(scope="module")
def killed_sweep(cluster, tmp_path_factory):
    """Runs the 5-job sweep as a client process and SIGKILLs worker 0 while it runs a job."""
    folder = tmp_path_factory.mktemp("sweep")
    spec = write(folder / "seeds.toml", SPEC)
    out = folder / "out"
    procs = Processes(folder)
    try:
        client = procs.start("client", [sys.executable, "-m", "tactus.sweep", "run", str(spec), "--out", str(out),
                                        "--scheduler-file", str(cluster["scheduler_file"])])
        victim = cluster["workers"][0]
        in_flight = wait_for(lambda: attempts_on(out, victim.pid), 120, "a job on worker 0")
        during = tactus.sweep.status(out)  # a job is in flight and the client is alive
        time.sleep(0.2)  # its tactus-headless is running (it writes the grasp file only at the end)
        victim.send_signal(signal.SIGKILL)
        victim.wait()
        killed_attempt = in_flight[0]
        killed_id = killed_attempt.name.split(".")[0]
        assert client.wait(timeout=300) == 0, (folder / "client.log").read_text()
        yield {"out": out, "spec": spec, "killed_id": killed_id, "killed_attempt": killed_attempt,
               "log": (folder / "client.log").read_text(), "status_during": during}
    finally:
        procs.kill_all()


def result_lines(out: Path):
    return [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]


def test_every_job_completes_once_after_a_worker_is_killed(killed_sweep):
    out = killed_sweep["out"]
    lines = result_lines(out)
    ids = [l["id"] for l in lines]
    assert len(ids) == len(SEEDS) and len(set(ids)) == len(SEEDS)  # no duplicate
    assert all(l["status"] == "done" for l in lines)
    assert sorted(int(l["grid"]["seed"]) for l in lines) == SEEDS
    assert killed_sweep["killed_id"] in ids
    for l in lines:
        assert [p.name for p in (out / "jobs" / l["id"]).iterdir()] == ["grasps.jsonl"]
        assert l["figures"]["grasps"] == 4.0 and l["wall_s"] > 0 and l["cpu_s"] > 0
    # The killed attempt's tactus-headless died with its worker: no orphan keeps writing there.
    wait_for(lambda: not commands_in(killed_sweep["killed_attempt"]), 10, "the killed job's command to end")


def test_the_killed_job_ran_again_on_the_other_worker(killed_sweep, cluster):
    killed = next(l for l in result_lines(killed_sweep["out"]) if l["id"] == killed_sweep["killed_id"])
    assert cluster["workers"][1].poll() is None
    assert killed["worker"] == cluster["address"]["w1"]


def test_job_files_equal_the_same_command_run_directly(killed_sweep, tmp_path):
    out = killed_sweep["out"]
    for line in result_lines(out):
        if line["id"] != killed_sweep["killed_id"]:
            other = line
            break
    for line in (next(l for l in result_lines(out) if l["id"] == killed_sweep["killed_id"]), other):
        direct = tmp_path / f"direct_{line['id']}.jsonl"
        argv = [HEADLESS, "grasps", "--object", "hammer", "--count", "4", "--seed", line["grid"]["seed"],
                "--out", str(direct)]
        subprocess.run(argv, check=True, capture_output=True, timeout=300)
        assert (out / "jobs" / line["id"] / "grasps.jsonl").read_bytes() == direct.read_bytes()


def test_rerun_runs_nothing(killed_sweep, cluster):
    out = killed_sweep["out"]
    before = (out / "results.jsonl").read_bytes()
    mtimes = {p: p.stat().st_mtime_ns for p in (out / "jobs").glob("*/grasps.jsonl")}
    done = sweep_cli("run", killed_sweep["spec"], "--out", out, "--scheduler-file", cluster["scheduler_file"])
    assert done.returncode == 0, done.stderr
    assert "nothing to run" in done.stderr
    assert (out / "results.jsonl").read_bytes() == before
    assert {p: p.stat().st_mtime_ns for p in mtimes} == mtimes
    assert not (out / "jobs" / ATTEMPTS).exists()  # the killed attempt's leftovers are gone


def test_status_and_summary_of_the_finished_sweep(killed_sweep):
    during = killed_sweep["status_during"]
    assert during["client_running"] and during["running"] >= 1
    assert during["done"] + during["running"] + during["failed"] + during["left"] == len(SEEDS)
    out = killed_sweep["out"]
    done = sweep_cli("status", out)
    assert done.returncode == 0
    assert done.stdout.startswith(f"done {len(SEEDS)} / running 0 / failed 0 / left 0")
    summary = sweep_cli("summary", out, "--by", "seed", "--json")
    assert summary.returncode == 0, summary.stderr
    groups = json.loads(summary.stdout)["groups"]
    assert [g["value"] for g in groups] == [str(s) for s in SEEDS]
    assert all(g["figures"]["grasps"]["mean"] == 4.0 for g in groups)
    assert "sweep: 5/5 done, 0 failed" in killed_sweep["log"]


def test_interrupted_client_loses_only_jobs_in_flight(cluster, tmp_path):
    # The client is SIGKILLed with jobs in flight; the rerun keeps every job that had finished.
    spec = write(tmp_path / "s.toml", 'kind = "grasps"\n[options]\nobject = "hammer"\ncount = 1\n[grid]\nseed = [7, 8, 9]\n')
    out = tmp_path / "out"
    procs = Processes(tmp_path)
    try:
        client = procs.start("client", [sys.executable, "-m", "tactus.sweep", "run", str(spec), "--out", str(out),
                                        "--scheduler-file", str(cluster["scheduler_file"])])
        wait_for(lambda: (out / "results.jsonl").exists() and (out / "results.jsonl").read_text().count("\n") >= 1,
                 120, "a first finished job")
        client.send_signal(signal.SIGKILL)
        client.wait()
    finally:
        procs.kill_all()
    first = {l["id"] for l in result_lines(out)}
    assert len(first) < 3  # jobs were left to run
    address = json.loads(cluster["scheduler_file"].read_text())["address"]  # this time by --address
    done = sweep_cli("run", spec, "--out", out, "--address", address)
    assert done.returncode == 0, done.stderr
    lines = result_lines(out)
    assert len(lines) == 3 and len({l["id"] for l in lines}) == 3
    assert first <= {l["id"] for l in lines}


def test_ctrl_c_exits_130_and_a_rerun_finishes(cluster, tmp_path):
    spec = write(tmp_path / "s.toml", 'kind = "grasps"\n[options]\nobject = "hammer"\ncount = 1\n[grid]\nseed = [10, 11, 12]\n')
    out = tmp_path / "out"
    procs = Processes(tmp_path)
    # The three jobs take about 1 s; the workers are stopped so that the sweep cannot end before the
    # SIGINT reaches the client (one that came after the sweep's end found it exiting: status 0 or -2).
    # client.json is written inside main(), after it installs its SIGINT handler, so once it exists
    # the SIGINT is the handler's.
    for worker in cluster["workers"]:
        worker.send_signal(signal.SIGSTOP)
    try:
        client = procs.start("client", [sys.executable, "-m", "tactus.sweep", "run", str(spec), "--out", str(out),
                                        "--scheduler-file", str(cluster["scheduler_file"])])
        wait_for(lambda: (out / "client.json").exists(), 120, "the client to start its jobs")
        client.send_signal(signal.SIGINT)
        assert client.wait(timeout=60) == 130
    finally:
        for worker in cluster["workers"]:
            worker.send_signal(signal.SIGCONT)
        procs.kill_all()
    assert "interrupted" in (tmp_path / "client.log").read_text()
    assert not (out / "client.json").exists()  # the client said goodbye: status counts nothing as running
    assert json.loads(sweep_cli("status", out, "--json").stdout)["running"] == 0
    done = sweep_cli("run", spec, "--out", out, "--scheduler-file", cluster["scheduler_file"])
    assert done.returncode == 0, done.stderr
    assert sorted(int(l["grid"]["seed"]) for l in result_lines(out)) == [10, 11, 12]
