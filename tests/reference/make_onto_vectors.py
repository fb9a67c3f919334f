#!/usr/bin/env python3
"""Reference vectors for the rotation that turns one vector onto another, from scipy's
Rotation.align_vectors with one pair: align_vectors([v], [u]) is the shortest rotation R with
R·û = v̂ (scipy ≥ 1.11). Pairs: random directions of random lengths, nearly parallel ones
(angles 1e-3 … 1e-9 rad), nearly opposite ones (π − 1e-3 … π − 1e-7), and the axes onto each
other. Exactly opposite pairs are left out: any perpendicular axis is right there, and scipy and
we choose differently (the Rust test checks those by R·û = v̂ and the angle π).

Quaternions are scalar-last (x, y, z, w), canonical (w ≥ 0).

Run:  python3 -m venv .venv && .venv/bin/pip install -r requirements.txt
      .venv/bin/python make_onto_vectors.py > onto.json
"""
import json
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

rng = np.random.default_rng(2026)


def unit(x):
    return x / np.linalg.norm(x)


def perpendicular(u):
    p = np.cross(u, [1.0, 0.0, 0.0] if abs(u[0]) < 0.9 else [0.0, 1.0, 0.0])
    return unit(p)


pairs = []
for _ in range(200):
    u = rng.normal(size=3) * rng.uniform(0.1, 10.0)
    v = rng.normal(size=3) * rng.uniform(0.1, 10.0)
    pairs.append((u, v))
for eps in [1e-3, 1e-5, 1e-7, 1e-9]:
    for _ in range(5):
        u = unit(rng.normal(size=3))
        p = perpendicular(u)
        pairs.append((u, np.cos(eps) * u + np.sin(eps) * p))
        pairs.append((u * 3.0, np.cos(np.pi - eps) * u + np.sin(np.pi - eps) * p))
eye = np.eye(3)
for i in range(3):
    for j in range(3):
        if i != j:
            pairs.append((eye[i], eye[j]))

cases = []
for u, v in pairs:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r, _ = Rotation.align_vectors([v], [u])
    q = r.as_quat(canonical=True)
    cases.append({"u": [float(x) for x in u], "v": [float(x) for x in v], "q": [float(x) for x in q]})

print(json.dumps({"scipy": scipy.__version__, "numpy": np.__version__, "cases": cases}, indent=1))
