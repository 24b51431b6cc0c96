"""Mean and standard error of each key figure of the complete jobs, per value of one parameter."""

from __future__ import annotations

import csv
import io
import json
import math
import os
from pathlib import Path
from typing import Any

from .errors import SweepError
from .store import done_ids, latest_by_id

ALL = "all"  # the one group when no --by is given


def _number(text: Any) -> float | None:
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def mean_and_standard_error(values: list[float]) -> tuple[float, float | None]:
    """Sample mean and its standard error s / sqrt(n) (s with n - 1); None for a single value."""
    n = len(values)
    mean = sum(values) / n
    if n < 2:
        return mean, None
    variance = sum((v - mean) ** 2 for v in values) / (n - 1)
    return mean, math.sqrt(variance / n)


def _value_text(value: Any) -> str:
    return " ".join(value) if isinstance(value, list) else ("true" if value is True else str(value))


def summarize(root: str | os.PathLike, by: str | None = None, *, write: bool = True) -> dict[str, Any]:
    """Groups the complete jobs of DIR by their value of option `by` (all in one group without it) and
    returns, per group, n and the mean and standard error of every key figure. With write, also
    DIR/summary[_by_PARAM].csv, .json and .png."""
    root = Path(root)
    if not (root / "results.jsonl").exists():
        raise SweepError(f"'{root}' holds no results.jsonl (no job of a sweep has finished there)")
    complete = done_ids(root)
    records = [r for jid, r in sorted(latest_by_id(root).items()) if jid in complete]
    if not records:
        raise SweepError(f"'{root}': no complete job to summarize")
    names = sorted({k for r in records for k in r.get("options", {})})
    if by is not None and by not in names:
        raise SweepError(f"--by: '{by}' is not an option of these jobs; allowed: {', '.join(names)}")
    groups: dict[str, list[dict[str, Any]]] = {}
    for r in records:
        key = ALL if by is None else _value_text(r["options"].get(by, "(default)"))
        groups.setdefault(key, []).append(r)
    numeric = all(_number(k) is not None for k in groups)
    order = sorted(groups, key=lambda k: (_number(k), k) if numeric else (0.0, k))
    figures = sorted({f for r in records for f in r.get("figures", {})})
    rows = []
    for key in order:
        row: dict[str, Any] = {"value": key, "n": len(groups[key]), "figures": {}}
        for f in figures:
            values = [r["figures"][f] for r in groups[key] if isinstance(r.get("figures", {}).get(f), (int, float))]
            if values:
                mean, se = mean_and_standard_error(values)
                row["figures"][f] = {"mean": mean, "standard_error": se, "n": len(values)}
        rows.append(row)
    result = {"by": by or ALL, "jobs": len(records), "figures": figures, "groups": rows}
    if write:
        stem = "summary" if by is None else f"summary_by_{by}"
        result["files"] = _write(root, stem, result)
    return result


def _csv_text(summary: dict[str, Any]) -> str:
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    header = [summary["by"], "n"]
    for f in summary["figures"]:
        header += [f"{f}_mean", f"{f}_standard_error"]
    w.writerow(header)
    for row in summary["groups"]:
        line = [row["value"], row["n"]]
        for f in summary["figures"]:
            cell = row["figures"].get(f)
            line += ["", ""] if cell is None else [repr(cell["mean"]),
                                                   "" if cell["standard_error"] is None else repr(cell["standard_error"])]
        w.writerow(line)
    return out.getvalue()


def _write_atomic(path: Path, data: bytes) -> None:
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_bytes(data)
    os.replace(tmp, path)


def _write(root: Path, stem: str, summary: dict[str, Any]) -> list[str]:
    csv_path, json_path, png_path = (root / f"{stem}.{ext}" for ext in ("csv", "json", "png"))
    _write_atomic(csv_path, _csv_text(summary).encode("utf-8"))
    _write_atomic(json_path, (json.dumps(summary, indent=1, sort_keys=True) + "\n").encode("utf-8"))
    _write_atomic(png_path, _plot(summary))
    return [str(csv_path), str(json_path), str(png_path)]


def _plot(summary: dict[str, Any]) -> bytes:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figures = summary["figures"] or ["(none)"]
    cols = min(3, len(figures))
    rows = math.ceil(len(figures) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.2 * rows), squeeze=False)
    values = [g["value"] for g in summary["groups"]]
    numeric = all(_number(v) is not None for v in values)
    x = [_number(v) for v in values] if numeric else list(range(len(values)))
    for ax, f in zip(axes.flat, figures):
        mean = [g["figures"].get(f, {}).get("mean", math.nan) for g in summary["groups"]]
        se = [g["figures"].get(f, {}).get("standard_error") or 0.0 for g in summary["groups"]]
        ax.errorbar(x, mean, yerr=se, marker="o", capsize=3)
        ax.set_title(f, fontsize=9)
        ax.set_xlabel(summary["by"])
        if not numeric:
            ax.set_xticks(x, [str(v) for v in values], rotation=30, fontsize=8)
    for ax in list(axes.flat)[len(figures):]:
        ax.axis("off")
    fig.suptitle(f"mean \u00b1 standard error over {summary['jobs']} jobs", fontsize=10)
    fig.tight_layout()
    buf = io.BytesIO()
    # No date in the PNG's metadata: the same results give the same bytes.
    fig.savefig(buf, format="png", dpi=90, metadata={"Software": None})
    plt.close(fig)
    return buf.getvalue()


def format_table(summary: dict[str, Any]) -> str:
    lines = [f"{summary['jobs']} complete jobs, by {summary['by']}"]
    for row in summary["groups"]:
        lines.append(f"{summary['by']} = {row['value']} (n = {row['n']}):")
        for f, cell in row["figures"].items():
            se = "n/a" if cell["standard_error"] is None else f"{cell['standard_error']:.6g}"
            lines.append(f"  {f}: {cell['mean']:.6g} \u00b1 {se}")
    return "\n".join(lines)
