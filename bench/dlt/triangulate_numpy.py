"""Vectorised numpy DLT triangulation: the peer of kinelab's kernel in bench_dlt_triangulation.

Same estimator as kinelab (the two linear DLT equations per camera, least squares through
the 3x3 normal equations, batched np.linalg.solve) and the same RMS reprojection residual,
vectorised over all points; a Python loop only over cameras. Timed here with
time.perf_counter (best of 2 runs), excluding the file read.

Input (written by the benchmark): float64 header [cams, frames, landmarks], then L1..L11 per
camera, then each camera's frames x (2 landmarks) image coordinates, then kinelab's result
(frames x landmarks x 3 positions, frames x landmarks residuals) for comparison.
Prints: numpy cams=<C> points=<P> seconds=<s> max_diff_m=<d> max_residual_diff_px=<r>
"""
import sys
import time

import numpy as np


def triangulate(coefs, uv):
    cams, points = uv.shape[0], uv.shape[1]
    normal = np.zeros((points, 3, 3))
    rhs = np.zeros((points, 3))
    for c in range(cams):
        L = coefs[c]
        u, v = uv[c, :, 0], uv[c, :, 1]
        au = np.stack([L[0] - u * L[8], L[1] - u * L[9], L[2] - u * L[10]], axis=1)
        av = np.stack([L[4] - v * L[8], L[5] - v * L[9], L[6] - v * L[10]], axis=1)
        normal += np.einsum("pi,pj->pij", au, au) + np.einsum("pi,pj->pij", av, av)
        rhs += au * (u - L[3])[:, None] + av * (v - L[7])[:, None]
    xyz = np.linalg.solve(normal, rhs[:, :, None])[:, :, 0]
    squared = np.zeros(points)
    for c in range(cams):
        L = coefs[c]
        w = xyz @ L[8:11] + 1.0
        du = (xyz @ L[0:3] + L[3]) / w - uv[c, :, 0]
        dv = (xyz @ L[4:7] + L[7]) / w - uv[c, :, 1]
        squared += du * du + dv * dv
    return xyz, np.sqrt(squared / cams)


def main():
    raw = np.fromfile(sys.argv[1], dtype=np.float64)
    cams, frames, landmarks = (int(x) for x in raw[:3])
    points = frames * landmarks
    at = 3
    coefs = raw[at:at + 11 * cams].reshape(cams, 11)
    at += 11 * cams
    uv = raw[at:at + cams * points * 2].reshape(cams, points, 2)
    at += cams * points * 2
    ref_xyz = raw[at:at + points * 3].reshape(points, 3)
    at += points * 3
    ref_res = raw[at:at + points]
    best = float("inf")
    for _ in range(2):
        t0 = time.perf_counter()
        xyz, res = triangulate(coefs, uv)
        best = min(best, time.perf_counter() - t0)
    print("numpy cams=%d points=%d seconds=%.6f max_diff_m=%.3e max_residual_diff_px=%.3e"
          % (cams, points, best, np.max(np.abs(xyz - ref_xyz)), np.max(np.abs(res - ref_res))))


if __name__ == "__main__":
    main()
