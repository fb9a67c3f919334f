#!/usr/bin/env python3
"""Reference vectors for the transform engine, from independent oracles.

* Euler angles, all 24 conventions: scipy.spatial.transform.Rotation.from_euler (scipy names:
  uppercase = intrinsic, lowercase = extrinsic; angles in degrees, in the order of the letters).
* Rotation about the axis through P1 and P2, rotation about a pivot, Rodrigues, shear by angle:
  mpmath at 50 significant digits (Rodrigues' formula written out), rounded once to f64, so each
  reference entry is the correctly rounded true value.

Run:  python3 -m venv .venv && .venv/bin/pip install -r requirements.txt
      .venv/bin/python make_transform_vectors.py > transforms.json
"""
import json
import sys

import mpmath as mp
import numpy as np
import scipy
from scipy.spatial.transform import Rotation

mp.mp.dps = 50
rng = np.random.default_rng(20261214)


def seqs():
    out = []
    axes = "xyz"
    for intrinsic in (True, False):
        for a in axes:
            for b in axes:
                for c in axes:
                    if a != b and b != c:
                        s = a + b + c
                        out.append(s.upper() if intrinsic else s)
    return out


def mat4(m3, t=(0, 0, 0)):
    return [
        [float(m3[0][0]), float(m3[0][1]), float(m3[0][2]), float(t[0])],
        [float(m3[1][0]), float(m3[1][1]), float(m3[1][2]), float(t[1])],
        [float(m3[2][0]), float(m3[2][1]), float(m3[2][2]), float(t[2])],
        [0.0, 0.0, 0.0, 1.0],
    ]


def rodrigues_mp(axis, theta_deg):
    a = [mp.mpf(x) for x in axis]
    n = mp.sqrt(sum(x * x for x in a))
    a = [x / n for x in a]
    th = mp.radians(mp.mpf(theta_deg))
    c, s = mp.cos(th), mp.sin(th)
    skew = [[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]]
    return [[(1 if i == j else 0) * c + a[i] * a[j] * (1 - c) + skew[i][j] * s for j in range(3)] for i in range(3)]


def about_point_mp(r, p):
    p = [mp.mpf(x) for x in p]
    rp = [sum(r[i][j] * p[j] for j in range(3)) for i in range(3)]
    return mat4(r, [p[i] - rp[i] for i in range(3)])


def text(x):
    """A number as a user would type it (short decimals, exactly representable here)."""
    return repr(float(x))


def main():
    euler = []
    for seq in seqs():
        triples = [[0.0, 0.0, 0.0], [90.0, -90.0, 180.0], [30.0, 45.0, 60.0]]
        triples += [list(np.round(rng.uniform(-180, 180, 3), 3)) for _ in range(4)]
        for t in triples:
            m = Rotation.from_euler(seq, t, degrees=True).as_matrix()
            euler.append({"sequence": seq, "angles_deg": [text(x) for x in t], "matrix": mat4(m)})

    axis = []
    for _ in range(40):
        p1 = list(np.round(rng.uniform(-10, 10, 3), 2))
        p2 = list(np.round(rng.uniform(-10, 10, 3), 2))
        th = float(np.round(rng.uniform(-360, 360), 2))
        r = rodrigues_mp([mp.mpf(text(b)) - mp.mpf(text(a)) for a, b in zip(p1, p2)], th)
        axis.append({"p1": [text(x) for x in p1], "p2": [text(x) for x in p2], "angle_deg": text(th),
                     "matrix": about_point_mp(r, [text(x) for x in p1])})
    # The d = 0 branch: axes parallel to x.
    for sign in (1, -1):
        p1 = [1.5, -2.0, 3.25]
        p2 = [1.5 + sign * 4.0, -2.0, 3.25]
        r = rodrigues_mp([sign, 0, 0], 37.5)
        axis.append({"p1": [text(x) for x in p1], "p2": [text(x) for x in p2], "angle_deg": "37.5",
                     "matrix": about_point_mp(r, p1)})

    pivot = []
    for _ in range(20):
        pf = list(np.round(rng.uniform(-10, 10, 3), 2))
        ax = list(np.round(rng.uniform(-1, 1, 3), 3))
        th = float(np.round(rng.uniform(-360, 360), 2))
        r = rodrigues_mp([text(x) for x in ax], th)
        pivot.append({"pivot": [text(x) for x in pf], "axis": [text(x) for x in ax], "angle_deg": text(th),
                      "matrix": about_point_mp(r, [text(x) for x in pf])})

    shear = []
    for th in [1.0, 10.0, 30.0, 45.0, 60.0, 89.5, 91.0, 135.0, 179.0, -30.0, 210.0]:
        shear.append({"angle_deg": text(th), "cot": float(mp.cot(mp.radians(mp.mpf(th))))})

    json.dump({
        "generator": "tests/reference/make_transform_vectors.py",
        "oracles": {"scipy": scipy.__version__, "numpy": np.__version__, "mpmath": mp.__version__},
        "euler": euler, "arbitrary_axis": axis, "pivot": pivot, "shear": shear,
    }, sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
