"""Sweeps of tactus-headless jobs on a Dask cluster: resumable, fault-tolerant (docs/sweeps.md).

    import tactus.sweep
    tactus.sweep.run("seeds.toml", out="out/seeds", local_workers=2)
    tactus.sweep.status("out/seeds")      # {"done": ..., "running": ..., "failed": ..., "left": ...}
    tactus.sweep.summary("out/seeds", by="epsilon")

The command line is `python3 -m tactus.sweep run|status|summary` (python3 -m tactus.sweep --help).
"""

from .errors import SweepError
from .runner import SlurmOptions, run
from .spec import Job, Sweep, load_sweep
from .store import status
from .summary import summarize as summary

__all__ = ["Job", "SlurmOptions", "Sweep", "SweepError", "load_sweep", "run", "status", "summary"]
