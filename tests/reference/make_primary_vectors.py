#!/usr/bin/env python3
"""Reference vectors for align with an infinite weight (scipy's primary vector): scipy's
Rotation.align_vectors(a, b, weights) with one weight np.inf, which matches that pair exactly
and turns about it to fit the others (the "align-constrain" algorithm), and its RSSD over the
other pairs. Sets of 2 to 8 pairs a = R·b + noise (noise 0, 1e-3, 0.1), the primary pair at
every position, weights 1 or random.

Quaternions are scalar-last (x, y, z, w), canonical (w ≥ 0).

Run:  python3 -m venv .venv && .venv/bin/pip install -r requirements.txt
      .venv/bin/python make_primary_vectors.py > primary.json
"""
import json

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

rng = np.random.default_rng(2029)


def canonical(q):
    q = np.asarray(q, dtype=float)
    for c in (q[3], q[0], q[1], q[2]):
        if c != 0:
            return q if c > 0 else -q
    return q


cases = []
for n in (2, 3, 5, 8):
    for noise in (0.0, 1e-3, 0.1):
        for p in range(n):
            r = Rotation.random(random_state=rng)
            b = rng.normal(size=(n, 3))
            a = r.apply(b) + noise * rng.normal(size=(n, 3))
            w = np.ones(n) if noise == 0.0 else rng.uniform(0.5, 2.0, size=n)
            w[p] = np.inf
            est, rssd = Rotation.align_vectors(a, b, w)
            cases.append({
                "a": a.tolist(),
                "b": b.tolist(),
                "primary": p,
                "weights": [None if np.isinf(x) else float(x) for x in w],
                "q": canonical(est.as_quat()).tolist(),
                "rssd": float(rssd),
            })

print(json.dumps({"generator": "make_primary_vectors.py", "scipy": scipy.__version__, "cases": cases}, indent=1))
