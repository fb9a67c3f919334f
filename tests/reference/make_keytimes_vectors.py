#!/usr/bin/env python3
"""Reference vectors for interpolation at key times, from scipy's Slerp(times, rotations): 3 to 7
random keyframes at random increasing times (gaps from 0.01 to 10, the first time anywhere in
[−5, 5]), each queried at 15 random times inside the span and at every key time itself.
scipy's Slerp turns each segment the short way (its delta is a rotation vector of angle ≤ π),
as the panel does with the shortest path on.

Quaternions are scalar-last (x, y, z, w), canonical (w ≥ 0).

Run:  python3 -m venv .venv && .venv/bin/pip install -r requirements.txt
      .venv/bin/python make_keytimes_vectors.py > keytimes.json
"""
import json

import numpy as np
import scipy
from scipy.spatial.transform import Rotation, Slerp

rng = np.random.default_rng(2030)

cases = []
for _ in range(60):
    n = int(rng.integers(3, 8))
    keys = Rotation.random(n, random_state=rng)
    gaps = 10.0 ** rng.uniform(-2, 1, size=n - 1)
    start = rng.uniform(-5, 5)
    times = np.concatenate([[start], start + np.cumsum(gaps)])
    query = np.concatenate([rng.uniform(times[0], times[-1], size=15), times])
    q = Slerp(times, keys)(query).as_quat(canonical=True)
    cases.append({
        "keys": [[float(c) for c in k] for k in keys.as_quat()],
        "times": [float(t) for t in times],
        "query": [float(t) for t in query],
        "q": [[float(c) for c in r] for r in q],
    })

print(json.dumps({"scipy": scipy.__version__, "numpy": np.__version__, "cases": cases}, indent=1))
