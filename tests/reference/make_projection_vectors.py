#!/usr/bin/env python3
"""Reference vectors for the projection matrices, in mpmath at 50 digits: glFrustum and glOrtho
as the OpenGL 2.1 reference pages write them (depth in [−1, 1]), the same volumes with depth in
[0, 1] (WebGPU and Direct3D's right-handed forms, as glm::frustumRH_ZO and orthoRH_ZO), and
gluPerspective from a vertical field of view and an aspect ratio (t = n·tan(θ/2), r = t·aspect).
Rows as on paper.

Run:  python3 -m venv .venv && .venv/bin/pip install -r requirements.txt
      .venv/bin/python make_projection_vectors.py > projection.json
"""
import json
import random

import mpmath as mp

mp.mp.dps = 50
random.seed(2026)


def frustum(l, r, b, t, n, f, zero):
    l, r, b, t, n, f = map(mp.mpf, (l, r, b, t, n, f))
    z, zw = (-f / (f - n), -f * n / (f - n)) if zero else (-(f + n) / (f - n), -2 * f * n / (f - n))
    return [[2 * n / (r - l), 0, (r + l) / (r - l), 0], [0, 2 * n / (t - b), (t + b) / (t - b), 0], [0, 0, z, zw], [0, 0, -1, 0]]


def ortho(l, r, b, t, n, f, zero):
    l, r, b, t, n, f = map(mp.mpf, (l, r, b, t, n, f))
    z, zw = (-1 / (f - n), -n / (f - n)) if zero else (-2 / (f - n), -(f + n) / (f - n))
    return [[2 / (r - l), 0, 0, -(r + l) / (r - l)], [0, 2 / (t - b), 0, -(t + b) / (t - b)], [0, 0, z, zw], [0, 0, 0, 1]]


def out(m):
    return [[float(x) for x in row] for row in m]


cases = []
for _ in range(60):
    n = 10 ** random.uniform(-3, 1)
    f = n * 10 ** random.uniform(0.1, 4)
    l, r = sorted(random.uniform(-5, 5) for _ in range(2))
    b, t = sorted(random.uniform(-5, 5) for _ in range(2))
    zero = random.random() < 0.5
    kind = random.choice(["frustum", "orthographic"])
    if kind == "orthographic":
        n = random.uniform(-5, 5)
        f = n + 10 ** random.uniform(-1, 3)
    m = frustum(l, r, b, t, n, f, zero) if kind == "frustum" else ortho(l, r, b, t, n, f, zero)
    cases.append({"kind": kind, "left": l, "right": r, "bottom": b, "top": t, "near": n, "far": f,
                  "depth": "zero" if zero else "minus_one", "rows": out(m)})
for _ in range(30):
    fov = random.uniform(1, 179)
    aspect = 10 ** random.uniform(-1, 1)
    n = 10 ** random.uniform(-2, 1)
    f = n * 10 ** random.uniform(0.1, 3)
    zero = random.random() < 0.5
    t = mp.mpf(n) * mp.tan(mp.radians(mp.mpf(fov)) / 2)
    r = t * mp.mpf(aspect)
    m = frustum(-r, r, -t, t, n, f, zero)
    cases.append({"kind": "perspective", "fov_deg": fov, "aspect": aspect, "near": n, "far": f,
                  "depth": "zero" if zero else "minus_one", "rows": out(m)})
print(json.dumps({"mpmath": mp.__version__, "dps": mp.mp.dps, "cases": cases}, indent=1))
