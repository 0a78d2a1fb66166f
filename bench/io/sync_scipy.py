#!/usr/bin/python3
"""The scipy peer of bench_io_sync: rate unification with scipy.interpolate.CubicSpline.

Usage: sync_scipy.py DATA_BIN
DATA_BIN holds 7 float64 (frames, columns, fps, sync_frame, rate, samples, first_k), the
frames x columns source matrix (row-major; columns = u0 v0 u1 v1 ...) and the
samples x columns kinelab result. Every column gets one natural cubic spline over the
camera's frame times ((f - sync_frame) / fps; the data has no gaps), evaluated at the
samples k = first_k .. first_k + samples - 1 at k / rate (the kinelab result's base). Prints seconds=... (CPU, best of 3) and
max_diff=... (max |scipy - kinelab| in px).
"""
import sys
import time

import numpy as np
from scipy.interpolate import CubicSpline


def main() -> None:
    raw = np.fromfile(sys.argv[1], dtype=np.float64)
    frames, columns, fps, sync_frame, rate, samples, first_k = raw[:7]
    frames, columns, samples, first_k = int(frames), int(columns), int(samples), int(first_k)
    source = raw[7 : 7 + frames * columns].reshape(frames, columns)
    result = raw[7 + frames * columns :].reshape(samples, columns)
    t_source = (np.arange(frames) - sync_frame) / fps
    k = np.arange(samples) + first_k
    t = k / rate
    inside = (t >= t_source[0]) & (t <= t_source[-1])
    best = float("inf")
    out = None
    for _ in range(3):
        c = time.process_time()
        out = np.full((samples, columns), np.nan)
        for j in range(columns):
            out[inside, j] = CubicSpline(t_source, source[:, j], bc_type="natural")(t[inside])
        best = min(best, time.process_time() - c)
    print(f"seconds={best:.6f}")
    print(f"max_diff={np.nanmax(np.abs(out - result)):.3e}")


if __name__ == "__main__":
    main()
