"""python3 -m tactus.sweep run|status|summary (docs/sweeps.md). Exit status: 0 done, 1 some jobs
failed, 2 bad input (nothing was run), 130 interrupted."""

from __future__ import annotations

import argparse
import contextlib
import json
import re
import signal
import sys
import threading

from .errors import SweepError

_SLURM_TIME = re.compile(r"^(\d+-)?\d{1,2}(:\d{2}){0,2}$")
_MEMORY = re.compile(r"^\d+(\.\d+)?\s*(B|KB|MB|GB|TB|KiB|MiB|GiB|TiB)$", re.IGNORECASE)


def _positive(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not an integer; give 1 or more") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"{v} is not allowed; give 1 or more")
    return v


def _non_negative(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not an integer; give 0 or more") from None
    if v < 0:
        raise argparse.ArgumentTypeError(f"{v} is not allowed; give 0 or more")
    return v


def _slurm_time(text: str) -> str:
    if not _SLURM_TIME.match(text):
        raise argparse.ArgumentTypeError(f"'{text}' is no Slurm time; give MM, HH:MM:SS or D-HH:MM:SS")
    return text


def _memory(text: str) -> str:
    if not _MEMORY.match(text):
        raise argparse.ArgumentTypeError(f"'{text}' is no memory size; give e.g. 2GB or 500MB")
    return text


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python3 -m tactus.sweep",
                                description="Sweeps of tactus-headless jobs on a Dask cluster (docs/sweeps.md).")
    sub = p.add_subparsers(dest="command", required=True, metavar="run|status|summary")

    r = sub.add_parser("run", help="run the jobs of a sweep file that DIR does not hold complete yet")
    r.add_argument("spec", metavar="SPEC", help="sweep file (TOML: kind, [options], [grid])")
    r.add_argument("--out", required=True, metavar="DIR", help="output folder (jobs/, results.jsonl)")
    where = r.add_mutually_exclusive_group()
    where.add_argument("--scheduler-file", metavar="F", help="join the cluster of `dask scheduler --scheduler-file F`")
    where.add_argument("--address", metavar="tcp://H:P", help="join the cluster of the scheduler at this address")
    where.add_argument("--local-workers", type=_positive, metavar="N",
                       help="start a LocalCluster of N single-threaded worker processes (default: the cores)")
    where.add_argument("--slurm", action="store_true", help="start workers as Slurm jobs (dask-jobqueue)")
    s = r.add_argument_group("Slurm (with --slurm)")
    s.add_argument("--slurm-workers", type=_positive, default=2, metavar="N", help="Slurm jobs, one worker each (default 2)")
    s.add_argument("--partition", metavar="P", help="Slurm partition (default: the cluster's)")
    s.add_argument("--time", type=_slurm_time, default="01:00:00", metavar="T", help="wall time per Slurm job (default 01:00:00)")
    s.add_argument("--memory", type=_memory, default="2GB", metavar="M", help="memory per Slurm job (default 2GB)")
    s.add_argument("--print-job-script", action="store_true", help="print the Slurm job script and run nothing")
    r.add_argument("--headless", metavar="PATH", help="tactus-headless to run (default: $TACTUS_HEADLESS, the build's, PATH)")
    r.add_argument("--retries", type=_non_negative, default=2, metavar="N",
                   help="attempts after a failed one before a job counts as failed (default 2)")
    r.add_argument("--quiet", action="store_true", help="no progress line on stderr")

    st = sub.add_parser("status", help="print done / running / failed / left of the sweep in DIR")
    st.add_argument("dir", metavar="DIR")
    st.add_argument("--json", action="store_true", help="print one JSON object")

    sm = sub.add_parser("summary", help="mean +- standard error of each key figure per parameter value")
    sm.add_argument("dir", metavar="DIR")
    sm.add_argument("--by", metavar="PARAM", help="group by this option's value (default: all jobs in one group)")
    sm.add_argument("--json", action="store_true", help="print one JSON object")
    return p


def _run(args: argparse.Namespace) -> int:
    from .headless import find_headless
    from .runner import SlurmOptions, run, slurm_cluster

    slurm_only = [f for f, given in (("--partition", args.partition is not None), ("--print-job-script", args.print_job_script))
                  if given]
    if slurm_only and not args.slurm:
        raise SweepError(f"{slurm_only[0]} is an option of --slurm")
    slurm = SlurmOptions(args.slurm_workers, args.partition, args.time, args.memory) if args.slurm else None
    # distributed is imported here, with a Ctrl-C held back until the import is done: an interrupt
    # raised inside an import can be lost (in a weakref callback of the import locks, which Python
    # prints and drops) or turned into another error, and leaves the package half imported.
    with _interrupt_deferred():
        try:
            import distributed  # noqa: F401  (connect() and slurm_cluster() use it)
        except ImportError:
            pass  # connect() says so when a run needs it
    if args.print_job_script:
        from .spec import load_sweep

        binary = find_headless(args.headless)
        load_sweep(args.spec, binary)  # the same checks as a run
        with slurm_cluster(slurm, binary) as cluster:
            print(cluster.job_script())
        return 0
    counts = run(args.spec, args.out, scheduler_file=args.scheduler_file, address=args.address,
                 local_workers=args.local_workers, slurm=slurm, headless=args.headless, retries=args.retries,
                 progress=None if args.quiet else sys.stderr)
    return 1 if counts["failed"] else 0


class Interrupted(KeyboardInterrupt):
    """What Ctrl-C raises while main() runs. Not a plain KeyboardInterrupt: CPython (3.11 measured)
    notes a plain one that leaves code run by exec() or eval() of a string (dataclasses and
    namedtuple build their methods that way, e.g. while distributed is imported) and ends the process
    by SIGINT at exit (status -2), even after main() caught it and returned 130. It notes only that
    exact type; every `except KeyboardInterrupt` still catches this one."""


def _on_sigint(signum, frame):
    raise Interrupted()


_held_back = False


def _hold_back(signum, frame):
    global _held_back
    _held_back = True


@contextlib.contextmanager
def _interrupt_deferred():
    """A Ctrl-C during the block is raised when the block is done (if main() installed _on_sigint)."""
    global _held_back
    if signal.getsignal(signal.SIGINT) is not _on_sigint:
        yield
        return
    _held_back = False
    signal.signal(signal.SIGINT, _hold_back)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, _on_sigint)
    if _held_back:
        raise Interrupted()


def main(argv: list[str] | None = None) -> int:
    # From here on a Ctrl-C is this handler's (one before main() is Python's: the process dies of SIGINT).
    in_main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGINT, _on_sigint) if in_main_thread else None
    try:
        return _main(argv)
    except KeyboardInterrupt:
        return _interrupted()
    except Exception as e:
        # Python 3.11 turns an exception raised in a class's __set_name__ (dataclass fields, e.g.
        # while distributed is imported) into a RuntimeError caused by it.
        if _caused_by_interrupt(e):
            return _interrupted()
        raise
    finally:
        if previous is not None:
            signal.signal(signal.SIGINT, previous)


def _main(argv: list[str] | None) -> int:
    args = parser().parse_args(argv)
    try:
        if args.command == "run":
            return _run(args)
        if args.command == "status":
            from .store import status

            s = status(args.dir)
            if args.json:
                print(json.dumps(s, sort_keys=True))
            else:
                print(f"done {s['done']} / running {s['running']} / failed {s['failed']} / left {s['left']}"
                      f" (of {s['total']} jobs{', client running' if s['client_running'] else ''})")
                for jid in s["failed_ids"]:
                    print(f"failed: {jid} (its error: last line of that id in {args.dir}/results.jsonl)")
            return 0
        from .summary import format_table, summarize

        result = summarize(args.dir, args.by)
        print(json.dumps(result, sort_keys=True) if args.json else format_table(result)
              + "\nwrote " + ", ".join(result["files"]))
        return 0
    except SweepError as e:
        print(f"error: python3 -m tactus.sweep {args.command}: {e}", file=sys.stderr)
        return 2


def _caused_by_interrupt(e: BaseException) -> bool:
    seen: set[int] = set()
    cause: BaseException | None = e
    while cause is not None and id(cause) not in seen:
        if isinstance(cause, KeyboardInterrupt):
            return True
        seen.add(id(cause))
        cause = cause.__cause__ or cause.__context__
    return False


def _interrupted() -> int:
    print("\nsweep: interrupted; complete jobs are kept, a rerun runs the rest", file=sys.stderr)
    return 130


if __name__ == "__main__":
    sys.exit(main())
