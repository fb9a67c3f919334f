#!/usr/bin/env python3
"""Reference vectors for the mean of rotations, from scipy's Rotation.mean (the chordal L2 mean:
the eigenvector of the largest eigenvalue of K = Σ wᵢ qᵢqᵢᵀ, found by numpy's eigh). Sets: 2 to 12
random rotations, unweighted and weighted; clusters of small spread around a random rotation
(spreads 1e-1 … 1e-6 rad), each member typed with a random sign (q or −q); and rotations spread
wide; pairs nearly a half turn apart (a small eigengap). Every case records λ₁ − λ₂ (from mpmath at 50 digits) so the Rust test can scale its
tolerance to the eigengap.

Quaternions are scalar-last (x, y, z, w); the mean is canonical (w ≥ 0).

Run:  python3 -m venv .venv && .venv/bin/pip install -r requirements.txt
      .venv/bin/python make_mean_vectors.py > mean.json
"""
import json

import mpmath
import numpy as np
import scipy
from scipy.spatial.transform import Rotation

mpmath.mp.dps = 50
rng = np.random.default_rng(2027)


def gap(quats, weights):
    """λ₁ − λ₂ of K at 50 digits."""
    k = mpmath.matrix(4, 4)
    for q, w in zip(quats, weights):
        q = [mpmath.mpf(float(c)) for c in q]
        n = mpmath.sqrt(sum(c * c for c in q))
        q = [c / n for c in q]
        for i in range(4):
            for j in range(4):
                k[i, j] += mpmath.mpf(float(w)) * q[i] * q[j]
    e, _ = mpmath.eigsy(k)
    e = sorted([e[i] for i in range(4)], reverse=True)
    return float(e[0] - e[1])


sets = []
for n in [2, 3, 4, 5, 8, 12]:
    for _ in range(12):
        qs = Rotation.random(n, random_state=rng).as_quat()
        sets.append((qs, np.ones(n)))
        sets.append((qs, rng.uniform(0.1, 5.0, size=n)))
for spread in [1e-1, 1e-2, 1e-4, 1e-6]:
    for _ in range(10):
        centre = Rotation.random(random_state=rng)
        n = int(rng.integers(2, 9))
        small = Rotation.from_rotvec(rng.normal(size=(n, 3)) * spread)
        qs = (centre * small).as_quat()
        qs = qs * rng.choice([-1.0, 1.0], size=(n, 1))
        sets.append((qs, np.ones(n)))
# Two rotations nearly a half turn apart: λ₁ − λ₂ = 2|q₁·q₂| is small and the mean is sensitive.
for delta in [1e-2, 1e-3, 1e-4, 1e-5, 1e-6]:
    for _ in range(3):
        a = Rotation.random(random_state=rng)
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        b = a * Rotation.from_rotvec(axis * (np.pi - delta))
        sets.append((np.array([a.as_quat(), b.as_quat()]), np.ones(2)))
# Not normalised as typed: the mean normalises each first.
for _ in range(10):
    qs = Rotation.random(4, random_state=rng).as_quat() * rng.uniform(0.2, 5.0, size=(4, 1))
    sets.append((qs, rng.uniform(0.0, 2.0, size=4)))

cases = []
for qs, w in sets:
    units = qs / np.linalg.norm(qs, axis=1, keepdims=True)
    m = Rotation.from_quat(units).mean(weights=w).as_quat(canonical=True)
    cases.append({
        "quats": [[float(c) for c in q] for q in qs],
        "weights": [float(x) for x in w],
        "mean": [float(c) for c in m],
        "gap": gap(qs, w),
    })

print(json.dumps({"scipy": scipy.__version__, "numpy": np.__version__, "mpmath": mpmath.__version__, "cases": cases}, indent=1))
