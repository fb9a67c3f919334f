"""Reference values for the core's exact numbers (crate/src/base/surd.rs), from mpmath at 60
digits, independently of the Rust core.

Each case is two numbers x and y of Q(sqrt 2, sqrt 3, sqrt 5, sqrt 6, sqrt 7, sqrt 14, ...),
each a list of terms [k, p, q] meaning (p/q)*sqrt(k) (k need not be squarefree: sqrt 12 is
2 sqrt 3), and the values, correctly rounded to f64, of x, y, x + y, x - y, x*y and x/y, with
the sign of x - y. The radicands and coefficients are the sizes of homework answers: the
lengths of integer axes (sqrt 14, sqrt 29, sqrt 182), the standard angles' sqrt 2, sqrt 3 and
sqrt 5. Run: python3 tests/reference/make_surd_vectors.py (writes surd.json next to it).
"""
import json
import os
import random

import mpmath

mpmath.mp.dps = 60
RADICANDS = [1, 1, 2, 3, 5, 6, 7, 10, 12, 13, 14, 21, 29, 42, 87, 182, 8, 50]


def value(terms):
    return mpmath.fsum(mpmath.mpf(p) / q * mpmath.sqrt(k) for k, p, q in terms)


def number(rng):
    n = rng.randint(1, 4)
    return [[rng.choice(RADICANDS), rng.randint(-40, 40) or 1, rng.randint(1, 30)] for _ in range(n)]


def f64(x):
    return float(x)


def main():
    rng = random.Random(41)
    cases = []
    while len(cases) < 240:
        x, y = number(rng), number(rng)
        if len(cases) % 12 == 0:
            # The same number written otherwise: sqrt(4k)/(2q) for sqrt(k)/q.
            y = [[4 * k, p, 2 * q] for k, p, q in x]
        vx, vy = value(x), value(y)
        if abs(vy) < mpmath.mpf(10) ** -30:
            continue
        d = vx - vy
        cases.append({
            "x": x,
            "y": y,
            "x_value": f64(vx),
            "y_value": f64(vy),
            "sum": f64(vx + vy),
            "difference": f64(d),
            "product": f64(vx * vy),
            "quotient": f64(vx / vy),
            "sign": 0 if abs(d) < mpmath.mpf(10) ** -50 else (1 if d > 0 else -1),
        })
    out = {
        "generator": "tests/reference/make_surd_vectors.py",
        "mpmath": mpmath.__version__,
        "cases": cases,
    }
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "surd.json")
    with open(path, "w") as f:
        json.dump(out, f, separators=(",", ":"))
        f.write("\n")


if __name__ == "__main__":
    main()
