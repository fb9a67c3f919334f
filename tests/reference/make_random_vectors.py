#!/usr/bin/env python3
"""Reference vectors for seeded random rotations: SplitMix64 written out here in Python (the same
integer arithmetic as crate/src/base/random.rs), its three numbers u₁, u₂, u₃ in [0, 1) as
exact fractions, and Shoemake's quaternion (√(1−u₁) sin 2πu₂, √(1−u₁) cos 2πu₂, √u₁ sin 2πu₃,
√u₁ cos 2πu₃) in mpmath at 50 digits, rounded to the nearest double. Seeds: 0, 1, 2026, 2⁵³ and
500 seeds drawn at random below 2⁵³.

Quaternions are scalar-last (x, y, z, w), as Shoemake's formula gives them (not canonical).

Run:  python3 -m venv .venv && .venv/bin/pip install -r requirements.txt
      .venv/bin/python make_random_vectors.py > random.json
"""
import json
import random

import mpmath

mpmath.mp.dps = 50
MASK = (1 << 64) - 1


def splitmix64(state):
    state = (state + 0x9E3779B97F4A7C15) & MASK
    z = state
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
    return state, z ^ (z >> 31)


def uniforms(seed):
    state, out = seed, []
    for _ in range(3):
        state, z = splitmix64(state)
        out.append(mpmath.mpf(z >> 11) / mpmath.mpf(2) ** 53)
    return out


def shoemake(u):
    r1, r2 = mpmath.sqrt(1 - u[0]), mpmath.sqrt(u[0])
    t1, t2 = 2 * mpmath.pi * u[1], 2 * mpmath.pi * u[2]
    return [r1 * mpmath.sin(t1), r1 * mpmath.cos(t1), r2 * mpmath.sin(t2), r2 * mpmath.cos(t2)]


rng = random.Random(2029)
seeds = [0, 1, 2026, 1 << 53] + [rng.randrange(1 << 53) for _ in range(500)]
cases = []
for seed in seeds:
    u = uniforms(seed)
    cases.append({"seed": seed, "u": [float(x) for x in u], "q": [float(x) for x in shoemake(u)]})

print(json.dumps({"mpmath": mpmath.__version__, "cases": cases}, indent=1))
