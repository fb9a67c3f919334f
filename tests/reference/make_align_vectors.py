#!/usr/bin/env python3
"""Reference vectors for the best rotation between two sets of vectors, from scipy's
Rotation.align_vectors(a, b, weights, return_sensitivity=True) (SVD of B = Σ wᵢ aᵢbᵢᵀ with
Kabsch's reflection guard): the rotation R with aᵢ ≈ R·bᵢ, the RSSD and the sensitivity matrix.
Sets: 2 to 12 pairs a = R·b + noise (noise 0, 1e-8, 1e-3, 0.1), unweighted and weighted; sets
whose unguarded best fit is a reflection (det B < 0); and b of very different lengths. Each case
also records K's eigengap λ₁ − λ₂ from mpmath at 50 digits, so the Rust test can scale its
tolerance to how well the rotation is determined.

Quaternions are scalar-last (x, y, z, w), canonical (w ≥ 0).

Run:  python3 -m venv .venv && .venv/bin/pip install -r requirements.txt
      .venv/bin/python make_align_vectors.py > align.json
"""
import json

import mpmath
import numpy as np
import scipy
from scipy.spatial.transform import Rotation

mpmath.mp.dps = 50
rng = np.random.default_rng(2028)


def davenport_gap(a, b, w):
    """λ₁ − λ₂ of Davenport's K at 50 digits."""
    B = mpmath.matrix(3, 3)
    for ai, bi, wi in zip(a, b, w):
        for i in range(3):
            for j in range(3):
                B[i, j] += mpmath.mpf(float(wi)) * mpmath.mpf(float(ai[i])) * mpmath.mpf(float(bi[j]))
    s = B[0, 0] + B[1, 1] + B[2, 2]
    z = [B[2, 1] - B[1, 2], B[0, 2] - B[2, 0], B[1, 0] - B[0, 1]]
    K = mpmath.matrix(4, 4)
    for i in range(3):
        for j in range(3):
            K[i, j] = B[i, j] + B[j, i] - (s if i == j else 0)
        K[i, 3] = z[i]
        K[3, i] = z[i]
    K[3, 3] = s
    e, _ = mpmath.eigsy(K)
    e = sorted([e[i] for i in range(4)], reverse=True)
    return float(e[0] - e[1])


sets = []
for n in [2, 3, 4, 6, 12]:
    for noise in [0.0, 1e-8, 1e-3, 1e-1]:
        for _ in range(8):
            r = Rotation.random(random_state=rng)
            b = rng.normal(size=(n, 3)) * rng.uniform(0.1, 10.0)
            a = r.apply(b) + rng.normal(size=(n, 3)) * noise
            w = np.ones(n) if rng.uniform() < 0.5 else rng.uniform(0.1, 5.0, size=n)
            sets.append((a, b, w))
# The unguarded best fit is a reflection: a is b mirrored, then turned.
for _ in range(20):
    n = int(rng.integers(3, 8))
    b = rng.normal(size=(n, 3))
    mirror = np.diag([1.0, 1.0, -1.0])
    a = Rotation.random(random_state=rng).apply(b @ mirror.T)
    sets.append((a, b, np.ones(n)))
# Lengths from 1e-3 to 1e3 in one set.
for _ in range(10):
    n = 5
    b = rng.normal(size=(n, 3)) * (10.0 ** rng.uniform(-3, 3, size=(n, 1)))
    a = Rotation.random(random_state=rng).apply(b) * rng.uniform(0.9, 1.1)
    sets.append((a, b, np.ones(n)))

cases = []
for a, b, w in sets:
    r, rssd, sens = Rotation.align_vectors(a, b, weights=w, return_sensitivity=True)
    B = (w[:, None] * a).T @ b
    cases.append({
        "a": [[float(c) for c in v] for v in a],
        "b": [[float(c) for c in v] for v in b],
        "weights": [float(x) for x in w],
        "q": [float(c) for c in r.as_quat(canonical=True)],
        "rssd": float(rssd),
        "sensitivity": [[float(c) for c in row] for row in sens],
        "det_b": float(np.linalg.det(B)),
        "gap": davenport_gap(a, b, w),
    })

print(json.dumps({"scipy": scipy.__version__, "numpy": np.__version__, "mpmath": mpmath.__version__, "cases": cases}, indent=1))
