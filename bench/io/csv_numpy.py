#!/usr/bin/python3
"""The numpy peer of bench_io_csv: the same reads and writes with numpy.

Usage: csv_numpy.py CAM_A_CSV CAM_B_CSV FRAMES_3D LANDMARKS OUT_DIR
Reads both 2D files with numpy.loadtxt (header skipped, NaN cells), then writes a
FRAMES_3D x (2 + 3 LANDMARKS) points table and a FRAMES_3D x (2 + 2 LANDMARKS) residuals
table with numpy.savetxt using '%.17g' (numpy has no shortest round-trip format; %.17g is
its round-trip one). Prints seconds_read=..., seconds_write=... (wall time) and
cpu_read=..., cpu_write=... (process CPU time), each the best of 2 runs.
"""
import os
import sys
import time

import numpy as np


def main() -> None:
    cam_a, cam_b, frames, landmarks, out_dir = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
    best_read = best_write = cpu_read = cpu_write = float("inf")
    rng = np.random.default_rng(1)
    points = rng.normal(0.0, 1.0, size=(frames, 2 + 3 * landmarks))
    residuals = np.abs(rng.normal(0.0, 1.0, size=(frames, 2 + 2 * landmarks)))
    for _ in range(2):
        t, c = time.perf_counter(), time.process_time()
        a = np.loadtxt(cam_a, delimiter=",", skiprows=1)
        b = np.loadtxt(cam_b, delimiter=",", skiprows=1)
        best_read = min(best_read, time.perf_counter() - t)
        cpu_read = min(cpu_read, time.process_time() - c)
        assert a.shape[0] > 0 and b.shape[0] > 0
        t, c = time.perf_counter(), time.process_time()
        np.savetxt(os.path.join(out_dir, "numpy_points3d.csv"), points, fmt="%.17g", delimiter=",")
        np.savetxt(os.path.join(out_dir, "numpy_residuals.csv"), residuals, fmt="%.17g", delimiter=",")
        best_write = min(best_write, time.perf_counter() - t)
        cpu_write = min(cpu_write, time.process_time() - c)
    print(f"seconds_read={best_read:.6f}")
    print(f"seconds_write={best_write:.6f}")
    print(f"cpu_read={cpu_read:.6f}")
    print(f"cpu_write={cpu_write:.6f}")


if __name__ == "__main__":
    main()
