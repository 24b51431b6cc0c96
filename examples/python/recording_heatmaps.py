"""A Tactus recording read with pandas, its tactile frames drawn as heat maps with matplotlib.

    tactus-headless teach --task scrape --demos 1 --seed 1 --out demos
    PYTHONPATH=build/release/python .venv/bin/python examples/python/recording_heatmaps.py demos/demo_00.jsonl --out heat.png

Recordings are JSON Lines (docs/recordings.md): a header line, then one line per 50 Hz frame.
tactus.io.read_recording gives the frames as a pandas DataFrame (one row per frame) and the
pressure images as a (frames, pads, rows, cols) array. The figure shows, per pad, the mean pressure over the recording and the frame of the
strongest contact, and the total normal force over time.
"""
import argparse
import json

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import tactus  # noqa: E402
import tactus.io  # noqa: E402


def read_recording(path):
    """(header dict, frames DataFrame, pressure array (frames, pads, rows, cols) in kPa), read by the
    engine's own reader (tactus.io.read_recording: the CLI's checks and messages)."""
    rec = tactus.io.read_recording(path)
    if len(rec) == 0:
        raise ValueError(f"{path}: the recording has no frames")
    frames = rec.frames.copy()
    frames["normal_force_total_n"] = rec.normal_force_n.sum(axis=1)
    return rec.header, frames, rec.pressure_kpa


def plot(header, frames, pressure, out):
    pads = pressure.shape[1]
    strongest = int(np.argmax(pressure.sum(axis=(1, 2, 3))))
    vmax = max(float(pressure.max()), 1e-9)
    fig, axes = plt.subplots(2, pads + 1, figsize=(4 * (pads + 1), 7), constrained_layout=True)
    for p in range(pads):
        for row, (image, title) in enumerate(((pressure[:, p].mean(axis=0), "mean"),
                                              (pressure[strongest, p], f"t = {frames['t'][strongest]:.2f} s"))):
            im = axes[row, p].imshow(image, cmap="viridis", vmin=0, vmax=vmax, origin="lower")
            axes[row, p].set_title(f"pad {p}, {title} (kPa)")
            axes[row, p].set_xlabel("column")
            axes[row, p].set_ylabel("row")
    fig.colorbar(im, ax=axes[:, :pads].ravel().tolist(), shrink=0.8)
    axes[0, pads].plot(frames["t"], frames["normal_force_total_n"])
    axes[0, pads].set_title("normal force on the pads, sum (N)")
    axes[0, pads].set_xlabel("t (s)")
    axes[1, pads].plot(frames["t"], frames["hand_z_m"])
    axes[1, pads].set_title("hand height (m)")
    axes[1, pads].set_xlabel("t (s)")
    fig.suptitle(f"{header.get('task', '?')} on {header.get('scene', '?')}: {len(frames)} frames")
    fig.savefig(out, dpi=80)
    plt.close(fig)
    return strongest


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("recording", help="a .jsonl recording (tactus-headless teach, the studio's recorder)")
    p.add_argument("--out", default="heatmaps.png", help="the figure (PNG)")
    a = p.parse_args(argv)
    header, frames, pressure = read_recording(a.recording)
    strongest = plot(header, frames, pressure, a.out)
    summary = {"frames": len(frames), "pads": pressure.shape[1], "strongest_frame": strongest,
               "max_pressure_kpa": float(pressure.max()), "out": a.out}
    print(json.dumps(summary))
    return summary


if __name__ == "__main__":
    main()
