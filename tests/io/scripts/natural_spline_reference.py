"""Reference values for the natural cubic spline test (tests/io/cubic_spline_test.cpp).

Usage: natural_spline_reference.py KNOTS_CSV QUERY_CSV OUT_CSV
KNOTS_CSV has columns t,y; QUERY_CSV has column x. Writes x,value,derivative with
scipy.interpolate.CubicSpline(t, y, bc_type='natural'), every number in repr() form
(shortest round-trip), so the C++ test reads exactly what scipy computed.
"""
import sys

import numpy as np
from scipy.interpolate import CubicSpline


def main(knots_csv: str, query_csv: str, out_csv: str) -> None:
    knots = np.loadtxt(knots_csv, delimiter=",", skiprows=1, ndmin=2)
    x = np.loadtxt(query_csv, delimiter=",", skiprows=1, ndmin=1)
    spline = CubicSpline(knots[:, 0], knots[:, 1], bc_type="natural")
    values = spline(x)
    slopes = spline(x, 1)
    with open(out_csv, "w", encoding="ascii") as out:
        out.write("x,value,derivative\n")
        for xi, vi, di in zip(x, values, slopes):
            out.write(f"{float(xi)!r},{float(vi)!r},{float(di)!r}\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3])
