#!/usr/bin/python3
"""Draws the sample hurdling truth as stick pictures (docs/images/sample_truth.png).

Reads data/hurdling/truth/points3d.csv, knee_angle.csv and events.csv (written by
scripts/make_sample_data.py) and draws, like the paper's Fig. 8, a stick figure every 1/12 s
seen from the side (X-Y) and from above (X-Z), with the hurdle, plus the takeoff-leg knee
angle against time (the paper's Fig. 11). Left-side links red, right-side blue, midline black.

Usage: /usr/bin/python3 scripts/plot_sample_truth.py [--data DIR] [--out PNG]
Needs numpy and matplotlib (Debian: python3-matplotlib); a documentation tool only.
"""

import argparse
import csv
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
HURDLE_X_M, HURDLE_HEIGHT_M, HURDLE_HALF_WIDTH_M = 0.0, 1.067, 0.60
LINKS = [("head", "right_shoulder"), ("head", "left_shoulder"), ("right_shoulder", "left_shoulder"),
         ("right_shoulder", "right_elbow"), ("right_elbow", "right_wrist"),
         ("left_shoulder", "left_elbow"), ("left_elbow", "left_wrist"),
         ("right_shoulder", "right_hip"), ("left_shoulder", "left_hip"), ("right_hip", "left_hip"),
         ("right_hip", "right_knee"), ("right_knee", "right_ankle"), ("right_ankle", "right_toe"),
         ("left_hip", "left_knee"), ("left_knee", "left_ankle"), ("left_ankle", "left_toe")]


def link_colour(a, b):
    if a.startswith("left") and b.startswith("left"):
        return "#d62728"
    if a.startswith("right") and b.startswith("right"):
        return "#1f77b4"
    return "#333333"


def read_table(path):
    with open(path, newline="", encoding="utf-8") as fh:
        rows = list(csv.reader(fh))
    return rows[0], rows[1:]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", type=pathlib.Path, default=ROOT / "data" / "hurdling")
    parser.add_argument("--out", type=pathlib.Path, default=ROOT / "docs" / "images" / "sample_truth.png")
    args = parser.parse_args()

    header, rows = read_table(args.data / "truth" / "points3d.csv")
    values = np.array([[float(x) for x in r] for r in rows])
    t = values[:, header.index("time_s")]
    pos = {h[:-2]: None for h in header[2:]}
    for lm in pos:
        pos[lm] = values[:, [header.index(f"{lm}_{c}") for c in "XYZ"]]
    _, knee_rows = read_table(args.data / "truth" / "knee_angle.csv")
    knee = np.array([[float(x) for x in r] for r in knee_rows])
    _, event_rows = read_table(args.data / "truth" / "events.csv")

    picks = sorted({int(np.argmin(np.abs(t - tk))) for tk in np.arange(t[0], t[-1] + 1e-9, 1.0 / 12.0)})

    fig = plt.figure(figsize=(15, 10))
    grid = fig.add_gridspec(3, 1, height_ratios=[2.1, 1.0, 1.2], hspace=0.38)
    side = fig.add_subplot(grid[0])
    top = fig.add_subplot(grid[1], sharex=side)
    angle = fig.add_subplot(grid[2])

    for ax, (j, label) in ((side, (1, "Y (m), up")), (top, (2, "Z (m), runner's right"))):
        for i in picks:
            for a, b in LINKS:
                ax.plot([pos[a][i, 0], pos[b][i, 0]], [pos[a][i, j], pos[b][i, j]],
                        color=link_colour(a, b), lw=1.3, solid_capstyle="round")
            ax.plot(pos["head"][i, 0], pos["head"][i, j], "o", color="#333333", ms=4)
        ax.set_ylabel(label)
        ax.set_aspect("equal")
        ax.grid(True, lw=0.3)
    side.plot([HURDLE_X_M, HURDLE_X_M], [0.0, HURDLE_HEIGHT_M], color="k", lw=3)
    side.plot([HURDLE_X_M - 0.05, HURDLE_X_M + 0.05], [HURDLE_HEIGHT_M] * 2, color="k", lw=5)
    side.axhline(0.0, color="#8c6d31", lw=1)
    side.set_ylim(-0.1, 2.1)
    side.set_title(f"Sample hurdling truth: side view (X-Y), a stick figure every 1/12 s "
                   f"({t[picks[0]]:.2f} .. {t[picks[-1]]:.2f} s); left side red, right side blue")
    top.plot([HURDLE_X_M, HURDLE_X_M], [-HURDLE_HALF_WIDTH_M, HURDLE_HALF_WIDTH_M], color="k", lw=3)
    top.set_title("view from above (X-Z)")
    top.set_xlabel("X (m), running direction")

    angle.plot(knee[:, 0], knee[:, 1], color="#d62728", lw=1.8, label="left (takeoff) knee angle")
    for k, ev in enumerate(event_rows):
        time_s, event, landmark = float(ev[0]), ev[1], ev[2]
        style = "-" if landmark.startswith("left") else "--"
        angle.axvline(time_s, color="#555555", ls=style, lw=0.8)
        angle.text(time_s + 0.004, 182 - 11 * (k % 2), f"{landmark.split('_')[0]} {event}", fontsize=7, va="top")
    angle.set_xlabel("time from the sync event (s)")
    angle.set_ylabel("knee angle (deg)")
    angle.set_ylim(30, 185)
    angle.set_yticks(range(40, 181, 20))
    angle.set_xlim(t[0], t[-1])
    angle.grid(True, lw=0.3)
    angle.set_title("takeoff-leg knee angle between knee->hip and knee->ankle (cf. the paper's Fig. 11); "
                    "solid: left toe events, dashed: right toe events")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=80, bbox_inches="tight", metadata={"Software": None})
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
