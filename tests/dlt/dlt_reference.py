"""Independent numpy implementation of the normalised DLT, used by dlt_cube_test.cpp.

Hartley & Zisserman alg. 4.2 written from the textbook with numpy's SVD and lstsq (no
kinelab code): object points shifted to their centroid and scaled to mean distance sqrt(3),
image points to sqrt(2); the right singular vector of the smallest singular value of the
2N x 12 system; de-normalised and divided by P34. Reconstruction: least squares of the two
linear DLT equations per camera (numpy lstsq, i.e. SVD).

Usage: python3 dlt_reference.py CONTROL.csv VIEW1.csv [VIEW2.csv ...]
Prints one line per view "L <view> <L1> ... <L11> <rms_px>" and one per point
"X <name> <X> <Y> <Z>" (all views), in the control points' unit.
"""
import sys

import numpy as np


def read(path, cols):
    names, rows = [], []
    with open(path) as f:
        header = f.readline().strip().split(",")
        idx = [header.index(c) for c in cols]
        for line in f:
            cells = line.strip().split(",")
            if len(cells) < len(header):
                continue
            names.append(cells[header.index("name")])
            rows.append([float(cells[i]) for i in idx])
    return names, np.array(rows)


def normaliser(x):
    d = x.shape[1]
    m = x.mean(axis=0)
    s = np.sqrt(d) / np.mean(np.linalg.norm(x - m, axis=1))
    t = np.eye(d + 1)
    t[:d, :d] *= s
    t[:d, d] = -s * m
    return t


def calibrate(xyz, uv):
    tx, tu = normaliser(xyz), normaliser(uv)
    xn = (tx @ np.c_[xyz, np.ones(len(xyz))].T).T
    un = (tu @ np.c_[uv, np.ones(len(uv))].T).T
    a = []
    for x, u in zip(xn, un):
        a.append(np.r_[x, np.zeros(4), -u[0] * x])
        a.append(np.r_[np.zeros(4), x, -u[1] * x])
    _, _, vt = np.linalg.svd(np.array(a))
    p = np.linalg.inv(tu) @ vt[-1].reshape(3, 4) @ tx
    p /= p[2, 3]
    proj = p @ np.c_[xyz, np.ones(len(xyz))].T
    proj = (proj[:2] / proj[2]).T
    rms = np.sqrt(np.mean(np.sum((proj - uv) ** 2, axis=1)))
    return p, rms


def reconstruct(ps, uvs):
    a, b = [], []
    for p, (u, v) in zip(ps, uvs):
        a.append(p[0, :3] - u * p[2, :3])
        b.append(u * p[2, 3] - p[0, 3])
        a.append(p[1, :3] - v * p[2, :3])
        b.append(v * p[2, 3] - p[1, 3])
    return np.linalg.lstsq(np.array(a), np.array(b), rcond=None)[0]


def main():
    names, xyz = read(sys.argv[1], ["X", "Y", "Z"])
    views = []
    for k, path in enumerate(sys.argv[2:]):
        vnames, uv = read(path, ["u", "v"])
        assert vnames == names, "image points must list the control points in order"
        p, rms = calibrate(xyz, uv)
        views.append((p, uv))
        coef = list(p.flatten()[:11])
        print("L", k, " ".join(repr(float(c)) for c in coef), repr(float(rms)))
    for i, n in enumerate(names):
        x = reconstruct([v[0] for v in views], [v[1][i] for v in views])
        print("X", n, " ".join(repr(float(c)) for c in x))


if __name__ == "__main__":
    main()
