#!/usr/bin/python3
"""Independent references for tests/filter, computed with scipy (run by /usr/bin/python3).

  butter ORDER_TOTAL CUTOFF_HZ FS_HZ
      b and a of scipy.signal.butter(m, Wn) for the zero-lag design: m = ORDER_TOTAL / 2 and
      the per-pass cutoff corrected by Winter's C on the pre-warped frequency,
      tan(pi f_p / fs) = tan(pi f_c / fs) / C, C = (2**(1/2) - 1)**(1/(2 m)).
      Prints "b <coefficients>" and "a <coefficients>".
  filtfilt ORDER_TOTAL CUTOFF_HZ FS_HZ INPUT [PADLEN]
      scipy.signal.filtfilt(b, a, x, padtype='odd'[, padlen=PADLEN]) of every column of the
      whitespace table INPUT (numbers only); prints the result, one row per line.
  winter ORDER_TOTAL CUTOFF_HZ
      the same for the 16 coordinate columns of Winter's Table A1 (the file is read here with
      numpy, independently of the C++ parser), fs = 105 / (t_last - t_first).
  residual ORDER_TOTAL STEPS TAIL_FROM TAIL_TO INPUT FS_HZ
      Winter's residual analysis over all columns of INPUT together (no missing samples):
      prints the residual curve "R <f> <r>", the tail line "line <a> <s>" and "cutoff <f>".
  batch FILE
      runs every line of FILE as one of the commands above (words separated by spaces),
      printing a line "---" after each one's output (one Python start for many references).
"""
import sys

import numpy as np
from scipy.signal import butter, filtfilt

WINTER = "/work/shared/data/kinematics/WinterTableA1.txt"


def design(order_total, cutoff_hz, fs_hz):
    m = order_total // 2
    c = (2.0 ** 0.5 - 1.0) ** (1.0 / (2 * m))
    f_pass = fs_hz / np.pi * np.arctan(np.tan(np.pi * cutoff_hz / fs_hz) / c)
    return butter(m, f_pass / (fs_hz / 2.0))


def zero_lag(x, b, a, padlen=None):
    if padlen is None:
        return filtfilt(b, a, x, padtype="odd")
    return filtfilt(b, a, x, padtype="odd", padlen=padlen)


def print_rows(y):
    for row in np.atleast_2d(y):
        print(" ".join("%.17g" % v for v in row))


def main(argv):
    cmd = argv[1]
    if cmd == "batch":
        with open(argv[2]) as f:
            for line in f:
                if line.strip():
                    main([argv[0]] + line.split())
                    print("---")
    elif cmd == "butter":
        b, a = design(int(argv[2]), float(argv[3]), float(argv[4]))
        print("b " + " ".join("%.17g" % v for v in b))
        print("a " + " ".join("%.17g" % v for v in a))
    elif cmd == "filtfilt":
        b, a = design(int(argv[2]), float(argv[3]), float(argv[4]))
        x = np.loadtxt(argv[5], ndmin=2)
        padlen = int(argv[6]) if len(argv) > 6 else None
        y = np.column_stack([zero_lag(x[:, j], b, a, padlen) for j in range(x.shape[1])])
        print_rows(y)
    elif cmd == "winter":
        d = np.loadtxt(WINTER, skiprows=2)
        fs = (d.shape[0] - 1) / (d[-1, 1] - d[0, 1])
        b, a = design(int(argv[2]), float(argv[3]), fs)
        print("fs %.17g" % fs)
        y = np.column_stack([zero_lag(d[:, j], b, a) for j in range(2, d.shape[1])])
        print_rows(y)
    elif cmd == "residual":
        order, steps = int(argv[2]), int(argv[3])
        tail_from, tail_to = float(argv[4]), float(argv[5])
        x = np.loadtxt(argv[6], ndmin=2)
        fs = float(argv[7])
        fn = fs / 2.0
        ks = np.arange(1, steps)
        fcs = fn * ks / steps
        res = []
        for fc in fcs:
            b, a = design(order, fc, fs)
            y = np.column_stack([zero_lag(x[:, j], b, a) for j in range(x.shape[1])])
            res.append(np.sqrt(np.mean((x - y) ** 2)))
        res = np.array(res)
        tail = (ks / steps >= tail_from - 1e-12) & (ks / steps <= tail_to + 1e-12)
        slope, intercept = np.polyfit(fcs[tail], res[tail], 1)
        for f, r in zip(fcs, res):
            print("R %.17g %.17g" % (f, r))
        print("line %.17g %.17g" % (intercept, slope))
        below = np.nonzero(res <= intercept)[0]
        if len(below) and below[0] > 0:
            i = below[0]
            f = fcs[i - 1] + (res[i - 1] - intercept) / (res[i - 1] - res[i]) * (fcs[i] - fcs[i - 1])
            print("cutoff %.17g" % f)
    else:
        sys.exit("unknown command " + cmd)


if __name__ == "__main__":
    main(sys.argv)
