"""scipy peer of bench_filter: zero-lag Butterworth of every column, and Winter's residual
analysis (99 cutoffs) of one column, with the same design and padding as kinelab.

Input (written by the benchmark): float64 header [rows, cols, fs, cutoff, order], then the
rows x cols matrix (column-major: each column contiguous), then kinelab's filtered matrix.
Prints: scipy seconds_filtfilt=<s> seconds_residual=<s> max_diff=<d>
(CPU time, best of 3 with time.process_time, excluding the file read).
"""
import sys
import time

import numpy as np
from scipy.signal import butter, filtfilt


def design(order, cutoff, fs):
    m = order // 2
    c = (2.0 ** 0.5 - 1.0) ** (1.0 / (2 * m))
    fp = fs / np.pi * np.arctan(np.tan(np.pi * cutoff / fs) / c)
    return butter(m, fp / (fs / 2.0))


def main(path):
    raw = np.fromfile(path, dtype=np.float64)
    rows, cols, fs, cutoff, order = int(raw[0]), int(raw[1]), raw[2], raw[3], int(raw[4])
    x = raw[5:5 + rows * cols].reshape(cols, rows).T
    ours = raw[5 + rows * cols:5 + 2 * rows * cols].reshape(cols, rows).T
    b, a = design(order, cutoff, fs)
    best = np.inf
    for _ in range(3):
        t0 = time.process_time()
        y = filtfilt(b, a, x, axis=0, padtype="odd")
        best = min(best, time.process_time() - t0)
    best_res = np.inf
    col = x[:, 0]
    for _ in range(3):
        t0 = time.process_time()
        res = []
        for k in range(1, 100):
            bk, ak = design(order, fs / 2 * k / 100, fs)
            res.append(np.sqrt(np.mean((col - filtfilt(bk, ak, col, padtype="odd")) ** 2)))
        best_res = min(best_res, time.process_time() - t0)
    print("scipy seconds_filtfilt=%.6g seconds_residual=%.6g max_diff=%.3g" % (best, best_res, np.max(np.abs(y - ours))))


if __name__ == "__main__":
    main(sys.argv[1])
