"""A second homework set (issue "Exact by construction"): the lecture's problems with a
student's own numbers rather than the slide's, with exact answers from sympy. Axes through
integer points whose length is not a whole number (sqrt 14, sqrt 6, sqrt 29, sqrt 11), pivots
off the origin about such axes, Rodrigues about (1, 2, 3), chains of translations, rotations
and scales and their inverses, points moved by them, Euler angles in ZYX, XYZ and ZXZ as
matrices and as quaternions, axis-angle to quaternion, quaternion products and inverses, and
SLERP between standard rotations about generic axes at t = 1/3 and 1/2.

Each problem is the request the page sends when a student types its inputs in the order the
problem states them, the key of the result, and sympy's answer as one simplified form and its
value correctly rounded to f64 (see sympy_lecture.add). Run:
python3 tests/reference/make_homework_own_numbers.py (writes homework_own_numbers.json).
"""
import json
import os

import sympy as sp

from sympy_lecture import Rx, Ry, Rz, S, T, about, add, axis_quat, canonical, deg, ham, point, problems, rodrigues, rows

E = {"exact": True}
R = sp.Rational


def seven(p1, p2, angle, pt=None):
    u = [b - a for a, b in zip(p1, p2)]
    m = about(u, angle * deg, p1)
    request = {"operation": {"op": "arbitrary_axis", "p1": [str(c) for c in p1], "p2": [str(c) for c in p2], "angle": str(angle)}, "options": E}
    if pt is None:
        return request, "matrix", rows(m)
    request["points"] = [[str(c) for c in pt]]
    return request, "point.1", point(m, pt)


def slerp(q0, q1, t):
    dot = sum(a * b for a, b in zip(q0, q1))
    omega = sp.acos(sp.nsimplify(dot))
    a, b = sp.sin((1 - t) * omega) / sp.sin(omega), sp.sin(t * omega) / sp.sin(omega)
    return [sp.simplify(a * x + b * y) for x, y in zip(q0, q1)]


# The 7-matrix method
for pid, p1, p2, angle, pt, text in [
    ("seven-111-234-30", (1, 1, 1), (2, 3, 4), 30, None, "Rotate by 30° about the axis through P1 = (1, 1, 1) and P2 = (2, 3, 4)."),
    ("seven-111-234-30-point", (1, 1, 1), (2, 3, 4), 30, (3, 2, 1), "Where does (3, 2, 1) go under 30° about the axis through (1, 1, 1) and (2, 3, 4)?"),
    ("seven-000-121-60", (0, 0, 0), (1, 2, 1), 60, None, "Rotate by 60° about the axis through the origin and (1, 2, 1)."),
    ("seven-102-336-90", (1, 0, 2), (3, 3, 6), 90, None, "Rotate by 90° about the axis through (1, 0, 2) and (3, 3, 6)."),
    ("seven-m120-133-45", (-1, 2, 0), (1, 3, 3), 45, None, "Rotate by 45° about the axis through (−1, 2, 0) and (1, 3, 3)."),
    ("seven-010-123-120-point", (0, 1, 0), (1, 2, 3), 120, (1, 1, 1), "Where does (1, 1, 1) go under 120° about the axis through (0, 1, 0) and (1, 2, 3)?"),
]:
    request, key, answer = seven(p1, p2, angle, pt)
    add(pid, "arbitrary_axis", text, "transform", request, key, answer)

# Pivots off the origin about axes of irrational length
for pid, pivot, axis, angle, pt, text in [
    ("pivot-123-110-90", (1, 2, 3), (1, 1, 0), 90, None, "The matrix of a 90° turn about the axis (1, 1, 0) through (1, 2, 3)."),
    ("pivot-201-123-60-point", (2, 0, 1), (1, 2, 3), 60, (1, 1, 1), "Turn (1, 1, 1) by 60° about the axis (1, 2, 3) through (2, 0, 1)."),
    ("pivot-111-011-45", (1, 1, 1), (0, 1, 1), 45, None, "The matrix of a 45° turn about the axis (0, 1, 1) through (1, 1, 1)."),
]:
    m = about(list(axis), angle * deg, list(pivot))
    request = {"operation": {"op": "pivot", "pivot": [str(c) for c in pivot], "axis": [str(c) for c in axis], "angle": str(angle)}, "options": E}
    if pt:
        request["points"] = [[str(c) for c in pt]]
        add(pid, "pivot", text, "transform", request, "point.1", point(m, pt))
    else:
        add(pid, "pivot", text, "transform", request, "matrix", rows(m))

# Rodrigues
for pid, axis, angle, pt, text in [
    ("rodrigues-123-30", (1, 2, 3), 30, None, "Rodrigues: 30° about a = (1, 2, 3)."),
    ("rodrigues-123-60-point", (1, 2, 3), 60, (1, 0, 0), "Rodrigues: rotate (1, 0, 0) by 60° about a = (1, 2, 3)."),
    ("rodrigues-211-45", (2, 1, 1), 45, None, "Rodrigues: 45° about a = (2, 1, 1)."),
]:
    m = rodrigues(list(axis), angle * deg)
    request = {"operation": {"op": "rodrigues", "axis": [str(c) for c in axis], "angle": str(angle)}, "options": E}
    if pt:
        request["points"] = [[str(c) for c in pt]]
        add(pid, "rodrigues", text, "transform", request, "point.1", point(m, pt))
    else:
        add(pid, "rodrigues", text, "transform", request, "matrix", rows(m))

# Chains (item 1 acts first) and inverses
add("chain-rx30-t123-s221-point", "chain", "First rotate (1, 1, 1) by 30° about x, then translate by (1, 2, 3), then scale by (2, 2, 1).", "transform",
    {"operation": {"op": "chain", "items": [{"op": "rotate", "axis": "x", "angle": "30"}, {"op": "translate", "d": ["1", "2", "3"]}, {"op": "scale", "s": ["2", "2", "1"]}]}, "options": E, "points": [["1", "1", "1"]]},
    "point.1", point(S(2, 2, 1) * T(1, 2, 3) * Rx(30 * deg), [1, 1, 1]))
add("chain-s123-rz45-t", "chain", "First scale by (1, 2, 3), then rotate by 45° about z, then translate by (−1, 0, 2).", "transform",
    {"operation": {"op": "chain", "items": [{"op": "scale", "s": ["1", "2", "3"]}, {"op": "rotate", "axis": "z", "angle": "45"}, {"op": "translate", "d": ["-1", "0", "2"]}]}, "options": E},
    "matrix", rows(T(-1, 0, 2) * Rz(45 * deg) * S(1, 2, 3)))
add("chain-about-110-ry60-point", "chain", "Translate by (−1, −1, 0), rotate by 60° about y, translate back; where does (2, 1, 0) go?", "transform",
    {"operation": {"op": "chain", "items": [{"op": "translate", "d": ["-1", "-1", "0"]}, {"op": "rotate", "axis": "y", "angle": "60"}, {"op": "translate", "d": ["1", "1", "0"]}]}, "options": E, "points": [["2", "1", "0"]]},
    "point.1", point(T(1, 1, 0) * Ry(60 * deg) * T(-1, -1, 0), [2, 1, 0]))
add("inverse-rodrigues-123-30", "inverse", "Invert the 30° rotation about (1, 2, 3).", "transform",
    {"operation": {"op": "inverse", "of": {"op": "rodrigues", "axis": ["1", "2", "3"], "angle": "30"}}, "options": E},
    "matrix", rows(rodrigues([1, 2, 3], 30 * deg).inv()))
add("inverse-pivot-123-110-60", "inverse", "Invert the 60° turn about the axis (1, 1, 0) through (1, 2, 3).", "transform",
    {"operation": {"op": "inverse", "of": {"op": "pivot", "pivot": ["1", "2", "3"], "axis": ["1", "1", "0"], "angle": "60"}}, "options": E},
    "matrix", rows(about([1, 1, 0], 60 * deg, [1, 2, 3]).inv()))
add("inverse-scale-rotation", "inverse", "Invert S(2, 3, 1/2) (then check it against 1/2, 1/3, 2).", "transform",
    {"operation": {"op": "inverse", "of": {"op": "scale", "s": ["2", "3", "1/2"]}}, "options": E},
    "matrix", rows(S(2, 3, R(1, 2)).inv()))

# Euler angles as matrices and as quaternions
ROT = {"X": Rx, "Y": Ry, "Z": Rz}
for pid, sequence, angles, text in [
    ("euler-zyx-15-30-45", "ZYX", (15, 30, 45), "R = Rz(15°)·Ry(30°)·Rx(45°) (ZYX)."),
    ("euler-xyz-45-30-60", "XYZ", (45, 30, 60), "R = Rx(45°)·Ry(30°)·Rz(60°) (intrinsic XYZ)."),
    ("euler-zxz-30-60-45", "Z-X-Z", (30, 60, 45), "Proper Euler ZXZ with (30°, 60°, 45°)."),
]:
    m = sp.eye(4)
    for axis, angle in zip(sequence.replace("-", ""), angles):
        m = m * ROT[axis](angle * deg)
    add(pid, "euler", text, "transform",
        {"operation": {"op": "euler", "sequence": sequence, "angles": [str(a) for a in angles]}, "options": E},
        "matrix", rows(m))

def quat_of_euler(factors):
    q = [0, 0, 0, 1]
    for axis, angle in factors:
        q = ham(q, axis_quat(axis, angle * deg))
    return canonical([sp.simplify(c) for c in q])


add("convert-euler-zyx-quat", "convert", "The quaternion of ZYX Euler angles (30°, 45°, 60°).", "rotation",
    {"operation": {"op": "convert", "from": "euler", "sequence": "ZYX", "angles": ["30", "45", "60"]}, "options": E},
    "quaternion", quat_of_euler([([0, 0, 1], 30), ([0, 1, 0], 45), ([1, 0, 0], 60)]))
add("convert-euler-zxz-quat", "convert", "The quaternion of ZXZ Euler angles (90°, 60°, 30°).", "rotation",
    {"operation": {"op": "convert", "from": "euler", "sequence": "Z-X-Z", "angles": ["90", "60", "30"]}, "options": E},
    "quaternion", quat_of_euler([([0, 0, 1], 90), ([1, 0, 0], 60), ([0, 0, 1], 30)]))

# Axis-angle to quaternion
for pid, axis, angle in [("convert-123-60", (1, 2, 3), 60), ("convert-110-90", (1, 1, 0), 90), ("convert-212-120", (2, 1, 2), 120)]:
    add(pid, "convert", f"The quaternion of {angle}° about {axis}.", "rotation",
        {"operation": {"op": "convert", "from": "axis_angle", "axis": [str(c) for c in axis], "angle": str(angle)}, "options": E},
        "quaternion", canonical(axis_quat(list(axis), angle * deg)))

# Quaternion algebra (x, y, z, w)
h = sp.sqrt(2) / 2
add("product-x90-y90", "algebra", "p·q for p = 90° about x and q = 90° about y: p = (√2/2, 0, 0, √2/2), q = (0, √2/2, 0, √2/2).", "rotation",
    {"operation": {"op": "algebra", "kind": "product", "p": ["sqrt(2)/2", "0", "0", "sqrt(2)/2"], "q": ["0", "sqrt(2)/2", "0", "sqrt(2)/2"]}, "options": E},
    "product", ham([h, 0, 0, h], [0, h, 0, h]))
add("product-half", "algebra", "p·q for p = (1, 2, 3, 4) and q = (1/2, 1/2, 1/2, 1/2).", "rotation",
    {"operation": {"op": "algebra", "kind": "product", "p": ["1", "2", "3", "4"], "q": ["1/2", "1/2", "1/2", "1/2"]}, "options": E},
    "product", ham([1, 2, 3, 4], [R(1, 2)] * 4))
add("inverse-1123", "algebra", "q⁻¹ for q = (1, 1, 2, 3).", "rotation",
    {"operation": {"op": "algebra", "kind": "inverse", "q": ["1", "1", "2", "3"]}, "options": E},
    "inverse", [R(-1, 15), R(-1, 15), R(-2, 15), R(3, 15)])

# SLERP between standard rotations about generic axes
keys = lambda a0, a1: [{"kind": "axis_angle", "axis": [str(c) for c in a], "angle": str(g)} for a, g in (a0, a1)]
add("slerp-123-third", "interpolate", "SLERP from 0° to 90° about (1, 2, 3), at t = 1/3.", "interpolation",
    {"operation": {"keys": keys(((1, 2, 3), 0), ((1, 2, 3), 90)), "t": "1/3"}, "options": E},
    "q.slerp", slerp(axis_quat([1, 2, 3], 0), axis_quat([1, 2, 3], 90 * deg), R(1, 3)))
add("slerp-x90-y90-half", "interpolate", "SLERP from 90° about x to 90° about y, at t = 1/2.", "interpolation",
    {"operation": {"keys": keys(((1, 0, 0), 90), ((0, 1, 0), 90)), "t": "1/2"}, "options": E},
    "q.slerp", slerp(axis_quat([1, 0, 0], 90 * deg), axis_quat([0, 1, 0], 90 * deg), R(1, 2)))
add("slerp-111-half", "interpolate", "SLERP from 0° to 120° about (1, 1, 1), at t = 1/2.", "interpolation",
    {"operation": {"keys": keys(((1, 1, 1), 0), ((1, 1, 1), 120)), "t": "1/2"}, "options": E},
    "q.slerp", slerp(axis_quat([1, 1, 1], 0), axis_quat([1, 1, 1], 120 * deg), R(1, 2)))

# Each answer written as one fraction, its nested roots denested (sqrt(2 + sqrt(3))/2 is
# (sqrt(2) + sqrt(6))/4): the form the issue asks the calculator to show.
def one_fraction(text):
    return str(sp.together(sp.sqrtdenest(sp.sympify(text))))


for p in problems:
    p["exact"] = [[one_fraction(c) for c in r] if isinstance(r, list) else one_fraction(r) for r in p["exact"]]

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "homework_own_numbers.json")
with open(out, "w", encoding="utf-8") as f:
    json.dump({"generator": "tests/reference/make_homework_own_numbers.py", "sympy": sp.__version__, "problems": problems}, f, ensure_ascii=False, indent=1)
print(f"{len(problems)} problems across {len({p['panel'] for p in problems})} panels -> {out}")
