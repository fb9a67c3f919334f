#!/usr/bin/env python3
"""Reference vectors for the look-at view matrix (gluLookAt as Mesa and glm::lookAtRH compute it:
the side vector normalised), in mpmath at 50 digits: f = (target − eye)/|target − eye|,
s = (f × up)/|f × up|, u = s × f, V = [s; u; −f] · T(−eye), rows as on paper. Cases: random
cameras at distances 1e-3 … 1e3, up vectors of random lengths that lean up to 1e-6 rad from the
direction of view, and the axis-aligned ones of the lecture's style.

Run:  python3 -m venv .venv && .venv/bin/pip install -r requirements.txt
      .venv/bin/python make_lookat_vectors.py > lookat.json
"""
import json
import random

import mpmath as mp

mp.mp.dps = 50
random.seed(2026)


def vec(a):
    return mp.matrix([mp.mpf(x) for x in a])


def cross(a, b):
    return mp.matrix([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def unit(a):
    return a / mp.norm(a)


def look_at(eye, target, up):
    e, t, w = vec(eye), vec(target), vec(up)
    f = unit(t - e)
    s = unit(cross(f, w))
    u = cross(s, f)
    r = [s, u, -f]
    return [[float(r[i][j]) for j in range(3)] + [float(-(r[i][0] * e[0] + r[i][1] * e[1] + r[i][2] * e[2]))] for i in range(3)] + [[0.0, 0.0, 0.0, 1.0]]


def rnd(scale):
    return [random.uniform(-1, 1) * scale for _ in range(3)]


cases = []
for _ in range(150):
    scale = 10 ** random.uniform(-3, 3)
    eye, target = rnd(scale), rnd(scale)
    up = rnd(10 ** random.uniform(-2, 2))
    cases.append((eye, target, up))
for lean in [1e-2, 1e-4, 1e-6]:
    for _ in range(5):
        eye, target = rnd(5), rnd(5)
        d = unit(vec(target) - vec(eye))
        p = unit(cross(d, vec(rnd(1))))
        up = [float(mp.cos(lean) * d[i] + mp.sin(lean) * p[i]) for i in range(3)]
        cases.append((eye, target, up))
cases += [
    ([0.0, 0.0, 5.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
    ([3.0, 3.0, 3.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
    ([0.0, 5.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, -1.0]),
    ([1.0, 2.0, 3.0], [4.0, 6.0, 3.0], [0.0, 0.0, 2.0]),
]
out = [{"eye": e, "target": t, "up": u, "view": look_at(e, t, u)} for e, t, u in cases]
print(json.dumps({"mpmath": mp.__version__, "dps": mp.mp.dps, "cases": out}, indent=1))
