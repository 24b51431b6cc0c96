"""tactus.sweep without a Dask cluster: grids, job ids, key figures, the checks of a sweep file
against the real tactus-headless (exit 2 before any job), summary statistics, the Slurm job script,
and one LocalCluster sweep with a failing job."""

import hashlib
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest

import tactus.sweep
from tactus.sweep import SweepError
from tactus.sweep.headless import command_info, parse_option_line
from tactus.sweep.jobs import key_figures
from tactus.sweep.spec import job_argv, job_id, parse_range, sweep_from_dict
from tactus.sweep.summary import mean_and_standard_error, summarize


def headless_binary() -> str:
    for name in ("TACTUS_HEADLESS_BIN", "TACTUS_HEADLESS"):
        if os.environ.get(name):
            return os.environ[name]
    built = Path(__file__).resolve().parents[2] / "build" / "release" / "tactus-headless"
    if not built.is_file():
        pytest.fail("no tactus-headless: set TACTUS_HEADLESS_BIN (ctest does) or build build/release")
    return str(built)


HEADLESS = headless_binary()


def sweep_cli(*args, cwd=None):
    env = dict(os.environ, TACTUS_HEADLESS=HEADLESS)
    return subprocess.run([sys.executable, "-m", "tactus.sweep", *map(str, args)], capture_output=True,
                          text=True, cwd=cwd, env=env, timeout=300)


def write(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


# ---------------------------------------------------------------- grids and ids

def test_integer_range_includes_both_ends():
    assert parse_range("1..30", "seed") == list(range(1, 31))
    assert parse_range(" -2 .. 1 ", "seed") == [-2, -1, 0, 1]


def test_step_range_has_no_binary_error():
    assert parse_range("0.1..0.5 step 0.1", "epsilon") == [0.1, 0.2, 0.3, 0.4, 0.5]
    assert parse_range("hammer", "object") is None


@pytest.mark.parametrize("text", ["5..1", "1..", "0.1..0.5 step 0", "a..b"])
def test_bad_ranges_are_refused(text):
    with pytest.raises(SweepError, match="range|not a range"):
        parse_range(text, "seed")


def test_job_id_is_a_hash_of_the_canonical_configuration():
    # Written out by hand: keys sorted, no spaces.
    text = '{"kind":"grasps","options":{"count":"2","object":"hammer","seed":"3"}}'
    expected = hashlib.sha256(text.encode()).hexdigest()[:12]
    assert job_id("grasps", {"seed": "3", "object": "hammer", "count": "2"}) == expected
    assert job_id("grasps", {"count": "2", "object": "hammer", "seed": "4"}) != expected


def test_grid_product_and_ids_do_not_depend_on_where_an_option_is_given():
    spec = {"kind": "grasps", "options": {"object": "hammer"}, "grid": {"count": [1, 2], "seed": "1..3"}}
    sweep = sweep_from_dict(spec, HEADLESS)
    assert len(sweep.jobs) == 6
    assert len({j.id for j in sweep.jobs}) == 6
    assert sweep.jobs[0].options == {"object": "hammer", "count": "1", "seed": "1"}
    moved = sweep_from_dict({"kind": "grasps", "options": {"object": "hammer", "count": 1, "seed": 1}}, HEADLESS)
    assert moved.jobs[0].id == sweep.jobs[0].id


def test_commands_with_threads_get_one_thread_per_job():
    sweep = sweep_from_dict({"kind": "reproduce localization", "grid": {"seed": [1, 2]}}, HEADLESS)
    assert all(j.options["threads"] == "1" for j in sweep.jobs)
    assert sweep.jobs[0].out == ""  # --out DIR: the job's folder itself
    assert sweep_from_dict({"kind": "grasps", "options": {"count": 1}}, HEADLESS).jobs[0].out == "grasps.jsonl"


def test_switches_and_repeatable_options_on_the_command_line():
    quick = sweep_from_dict({"kind": "reproduce all", "grid": {"quick": [True, False]}}, HEADLESS)
    assert [job_argv(j, "/o") for j in quick.jobs] == [
        ["reproduce", "all", "--quick", "--threads", "1", "--out", "/o", "--json"],
        ["reproduce", "all", "--threads", "1", "--out", "/o", "--json"]]
    learn = sweep_from_dict({"kind": "learn", "options": {"skill": "s.json", "scene": ["scrape", "scrape-ramp"]},
                             "grid": {"epsilon": [0.5]}}, HEADLESS)
    assert job_argv(learn.jobs[0], "/o") == ["learn", "--skill", "s.json", "--scene", "scrape", "--scene", "scrape-ramp",
                                             "--epsilon", "0.5", "--threads", "1", "--out", "/o", "--json"]
    with pytest.raises(SweepError, match="takes one value"):
        sweep_from_dict({"kind": "learn", "options": {"skill": ["a", "b"]}}, HEADLESS)
    with pytest.raises(SweepError, match="is a switch"):
        sweep_from_dict({"kind": "reproduce all", "options": {"quick": 1}}, HEADLESS)


def test_equal_grid_values_are_one_job():
    sweep = sweep_from_dict({"kind": "grasps", "grid": {"seed": [1, "1", 2]}}, HEADLESS)
    assert [j.options["seed"] for j in sweep.jobs] == ["1", "2"]


def test_key_figures_are_the_numbers_of_the_printed_object():
    printed = {"object": "hammer", "grasps": 2, "mean_active_cells": 7.5, "ok": True,
               "mean_travel_cm": {"push": 1.25, "pull": -0.5}, "actions": [{"x": 1}]}
    assert key_figures(printed) == {"grasps": 2.0, "mean_active_cells": 7.5, "mean_travel_cm.push": 1.25,
                                    "mean_travel_cm.pull": -0.5}


def test_learning_runs_give_their_final_reward():
    printed = {"runs": 3, "tasks": [{"scene": "scrape", "improvement": 0.5,
                                     "zero_feedback": {"mean_reward": -3.0},
                                     "sets": [{"mean_reward": -2.0}, {"mean_reward": -1.5}]}]}
    figures = key_figures(printed)
    assert figures["final_mean_reward"] == -1.5
    assert figures["improvement"] == 0.5
    assert figures["zero_feedback_mean_reward"] == -3.0


@pytest.mark.parametrize("line,name,value,repeatable", [
    ("  --json                  print one JSON object", "json", "", False),
    ("  --count N               number of grasps", "count", "N", False),
    ("  --scene NAME|PATH       a scene (repeatable)", "scene", "NAME|PATH", True),
    ("  --localization voting|true-pose  first-image pose", "localization", "voting|true-pose", False),
    ("  --abcdefghijklmnopqrstu help text", "abcdefghijklmnopqrstu", "", False),  # flag fills the column
])
def test_option_lines_of_help_text(line, name, value, repeatable):
    opt = parse_option_line(line)
    assert (opt.name, opt.value, opt.repeatable) == (name, value, repeatable)


def test_option_table_read_from_the_binary():
    learn = command_info(HEADLESS, "learn")
    assert learn.options["scene"].repeatable and not learn.options["skill"].repeatable
    assert learn.options["out"].value == "DIR" and learn.options["json"].is_switch
    assert "help" not in learn.options
    assert command_info(HEADLESS, "reproduce all").options["quick"].is_switch


# ---------------------------------------------------------------- bad sweep files: exit 2, nothing started

@pytest.mark.parametrize("body,named", [
    ('kind = "grasp-o-matic"\n', "grasp-o-matic"),
    ('kind = "grasps"\n[options]\nobjekt = "hammer"\n', "objekt"),
    ('kind = "grasps"\n[options]\nobject = "hammer"\n[grid]\nsead = "1..3"\n', "sead"),
    ('kind = "grasps"\n[options]\nout = "x.jsonl"\n', "'out' is set by the sweep"),
    ('kind = "grasps"\n[options]\njson = 3\n', "'json' is set by the sweep"),
    ('kind = "grasps"\n[grid]\nseed = "9..1"\n', "empty"),
    ('kind = "grasps"\nseeds = 3\n', "unknown key 'seeds'"),
    ('kind = "grasps\n', "not valid TOML"),
])
def test_bad_sweep_file_exits_2_naming_it_before_any_job(tmp_path, body, named):
    spec = write(tmp_path / "bad.toml", body)
    out = tmp_path / "out"
    done = sweep_cli("run", spec, "--out", out, "--local-workers", 1)
    assert done.returncode == 2, done.stderr
    assert named in done.stderr
    assert not out.exists()  # no folder, no results.jsonl: no job was started


def test_unknown_kind_lists_the_allowed_kinds(tmp_path):
    done = sweep_cli("run", write(tmp_path / "s.toml", 'kind = "nope"\n'), "--out", tmp_path / "o")
    assert "grasps" in done.stderr and "reproduce localization" in done.stderr


def test_bad_command_line_options_exit_2(tmp_path):
    spec = write(tmp_path / "s.toml", 'kind = "grasps"\n')
    assert sweep_cli("run", spec, "--out", tmp_path / "o", "--local-workers", 0).returncode == 2
    assert sweep_cli("run", spec, "--out", tmp_path / "o", "--partition", "p").returncode == 2
    assert sweep_cli("run", spec, "--out", tmp_path / "o", "--slurm", "--time", "soon").returncode == 2
    assert sweep_cli("run", spec, "--out", tmp_path / "o", "--headless", tmp_path / "none").returncode == 2
    missing = sweep_cli("run", spec, "--out", tmp_path / "o", "--scheduler-file", tmp_path / "none.json")
    assert missing.returncode == 2 and "--scheduler-file" in missing.stderr
    assert not (tmp_path / "o").exists()
    status = sweep_cli("status", tmp_path / "nothing")
    assert status.returncode == 2 and "sweep.json" in status.stderr


def test_python_api_raises_value_error(tmp_path):
    with pytest.raises(ValueError, match="objekt"):
        tactus.sweep.run(write(tmp_path / "s.toml", 'kind = "grasps"\n[options]\nobjekt = 1\n'),
                         tmp_path / "o", headless=HEADLESS)
    with pytest.raises(ValueError, match="local-workers"):
        tactus.sweep.run(tmp_path / "s.toml", tmp_path / "o", headless=HEADLESS, local_workers=0)
    with pytest.raises(ValueError, match="retries"):
        tactus.sweep.run(tmp_path / "s.toml", tmp_path / "o", headless=HEADLESS, retries=-1)


# ---------------------------------------------------------------- summary

def test_standard_error_by_hand():
    # 1, 2, 3, 6: mean 3, sample variance (4 + 1 + 0 + 9) / 3 = 14/3, se = sqrt(14/3 / 4)
    mean, se = mean_and_standard_error([1.0, 2.0, 3.0, 6.0])
    assert mean == 3.0
    assert se == pytest.approx(math.sqrt(14.0 / 12.0), rel=1e-12)
    assert mean_and_standard_error([4.0]) == (4.0, None)


def fake_results(root: Path, rows):
    (root / "jobs").mkdir(parents=True)
    with open(root / "results.jsonl", "w") as f:
        for i, (epsilon, seed, reward, status) in enumerate(rows):
            jid = f"job{i}"
            if status == "done":
                (root / "jobs" / jid).mkdir()
            f.write(json.dumps({"id": jid, "status": status, "options": {"epsilon": epsilon, "seed": seed},
                                "figures": {"final_mean_reward": reward}}) + "\n")


def test_summary_groups_by_a_parameter_over_seeds(tmp_path):
    fake_results(tmp_path, [("0.5", "1", -2.0, "done"), ("0.5", "2", -4.0, "done"),
                            ("1.0", "1", -1.0, "done"), ("1.0", "2", -3.0, "done"), ("1.0", "3", -99.0, "failed")])
    s = summarize(tmp_path, "epsilon")
    assert [g["value"] for g in s["groups"]] == ["0.5", "1.0"]
    cell = s["groups"][1]["figures"]["final_mean_reward"]
    assert cell["n"] == 2 and cell["mean"] == -2.0 and cell["standard_error"] == pytest.approx(1.0)
    lines = (tmp_path / "summary_by_epsilon.csv").read_text().splitlines()
    assert lines[0] == "epsilon,n,final_mean_reward_mean,final_mean_reward_standard_error"
    assert lines[1] == "0.5,2,-3.0,1.0"
    assert json.loads((tmp_path / "summary_by_epsilon.json").read_text())["groups"][0]["n"] == 2
    assert (tmp_path / "summary_by_epsilon.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(SweepError, match="allowed: epsilon, seed"):
        summarize(tmp_path, "sigma")


def test_summary_cli_without_by_is_one_group(tmp_path):
    fake_results(tmp_path, [("0.5", "1", -2.0, "done"), ("1.0", "1", -4.0, "done")])
    done = sweep_cli("summary", tmp_path, "--json")
    assert done.returncode == 0, done.stderr
    s = json.loads(done.stdout)
    assert s["by"] == "all" and s["groups"][0]["figures"]["final_mean_reward"]["mean"] == -3.0


# ---------------------------------------------------------------- Slurm, without Slurm

def test_slurm_job_script_has_partition_time_memory_and_one_thread(tmp_path):
    spec = write(tmp_path / "s.toml", 'kind = "grasps"\n[options]\nobject = "hammer"\ncount = 2\n')
    done = sweep_cli("run", spec, "--out", tmp_path / "o", "--slurm", "--partition", "short", "--time", "00:20:00",
                     "--memory", "3GB", "--print-job-script")
    assert done.returncode == 0, done.stderr
    script = done.stdout
    assert "#SBATCH -p short" in script
    assert "#SBATCH -t 00:20:00" in script
    assert "#SBATCH --mem=3G" in script
    assert "#SBATCH --cpus-per-task=1" in script
    assert "--nthreads 1" in script
    assert f"export TACTUS_HEADLESS={HEADLESS}" in script
    assert not (tmp_path / "o").exists()


# ---------------------------------------------------------------- failing jobs on a LocalCluster

def test_a_job_refusing_its_input_fails_at_once_and_the_sweep_goes_on(tmp_path):
    # simulate --seconds -1 is refused by tactus-headless (exit status 2): no retry can change that.
    spec = write(tmp_path / "s.toml", 'kind = "simulate"\n[options]\nscene = "grasp"\n[grid]\nseconds = [0, -1]\n')
    out = tmp_path / "out"
    done = sweep_cli("run", spec, "--out", out, "--local-workers", 1, "--retries", 2)
    assert done.returncode == 1, done.stderr  # some job failed
    lines = [json.loads(l) for l in (out / "results.jsonl").read_text().splitlines()]
    by_seconds = {l["grid"]["seconds"]: l for l in lines}
    assert by_seconds["0"]["status"] == "done"
    assert by_seconds["0"]["figures"]["simulated_s"] == 0.0
    failed = by_seconds["-1"]
    assert failed["status"] == "failed" and failed["attempts"] == 1
    assert "exit status 2" in failed["error"] and "--seconds" in failed["error"]
    assert not (out / "jobs" / failed["id"]).exists()
    assert sorted(p.name for p in (out / "jobs" / by_seconds["0"]["id"]).iterdir()) == []  # simulate writes no file
    assert "Traceback" not in done.stderr  # the workers' logs stay out of the progress line
    status = json.loads(sweep_cli("status", out, "--json").stdout)
    assert (status["done"], status["failed"], status["running"], status["left"]) == (1, 1, 0, 0)


def test_a_job_failing_every_attempt_is_failed_and_a_rerun_runs_it_again(tmp_path):
    # The real tactus-headless behind a wrapper whose first two runs of the job exit 1, as a crash would.
    count = tmp_path / "calls"
    wrapper = write(tmp_path / "flaky-headless", f"""#!/bin/sh
case "$*" in *--help*) exec "{HEADLESS}" "$@";; esac
echo x >> "{count}"
if [ "$(wc -l < "{count}")" -le 2 ]; then echo "flaky: attempt $(wc -l < "{count}") fails" >&2; exit 1; fi
exec "{HEADLESS}" "$@"
""")
    wrapper.chmod(0o755)
    spec = write(tmp_path / "s.toml", 'kind = "simulate"\n[options]\nscene = "grasp"\nseconds = 0\n')
    out = tmp_path / "out"
    first = sweep_cli("run", spec, "--out", out, "--local-workers", 1, "--retries", 1, "--headless", wrapper)
    assert first.returncode == 1, first.stderr
    assert count.read_text().count("x") == 2  # 1 attempt + 1 retry
    [failed] = [json.loads(l) for l in (out / "results.jsonl").read_text().splitlines()]
    assert failed["status"] == "failed" and failed["attempts"] == 2
    assert "exit status 1" in failed["error"] and "flaky: attempt 2 fails" in failed["error"]
    second = sweep_cli("run", spec, "--out", out, "--local-workers", 1, "--retries", 1, "--headless", wrapper)
    assert second.returncode == 0, second.stderr
    lines = [json.loads(l) for l in (out / "results.jsonl").read_text().splitlines()]
    assert [l["status"] for l in lines] == ["failed", "done"] and lines[0]["id"] == lines[1]["id"]
    assert json.loads(sweep_cli("status", out, "--json").stdout)["done"] == 1


def test_a_line_cut_by_a_killed_client_is_skipped_and_not_glued_to_the_next(tmp_path):
    from tactus.sweep.store import Results, read_results

    (tmp_path / "jobs" / "a").mkdir(parents=True)
    (tmp_path / "results.jsonl").write_text('{"id": "a", "status": "done"}\n{"id": "b", "sta')
    results = Results(tmp_path)
    assert results.done == {"a"}
    assert not results.append({"id": "a", "status": "done"})  # never a second done line of an id
    assert results.append({"id": "c", "status": "failed"})
    results.close()
    assert [r["id"] for r in read_results(tmp_path)] == ["a", "c"]
