"""Homework-style problems across every panel, with exact answers from sympy (issue "Homework
flow without traps"). Each problem is the request the page sends when a student types the
problem's inputs in the order the problem states them, the key of the result it is read from, and the
answer: sympy's exact form (as text) and its value correctly rounded to f64.

The answers are computed here from the definitions in the lecture, independently of the Rust
core: rotation matrices, products of 4x4 matrices, Rodrigues' formula, Hamilton's product,
q^-1 = q*/|q|^2, log q, SLERP by its angle. Run: python3 tests/reference/make_homework.py
(writes tests/reference/homework.json next to it).
"""
import json
import os

import sympy as sp

from sympy_lecture import *  # noqa: F401,F403 (the lecture's constructions)
from sympy_lecture import problems, add

E = {"exact": True}
# translate
add("translate-point", "translate", "Translate the point (1, 2, 3) by d = (2, −1, 3).", "transform",
    {"operation": {"op": "translate", "d": ["2", "-1", "3"]}, "options": E, "points": [["1", "2", "3"]]},
    "point.1", point(T(2, -1, 3), [1, 2, 3]))
add("translate-fractions", "translate", "Write T(1/2, 1/3, −1/4).", "transform",
    {"operation": {"op": "translate", "d": ["1/2", "1/3", "-1/4"]}, "options": E},
    "matrix", rows(T(sp.Rational(1, 2), sp.Rational(1, 3), sp.Rational(-1, 4))))
# scale
add("scale-point", "scale", "Scale the point (1, 4, 1) by (2, 1/2, 3).", "transform",
    {"operation": {"op": "scale", "s": ["2", "1/2", "3"]}, "options": E, "points": [["1", "4", "1"]]},
    "point.1", point(S(2, sp.Rational(1, 2), 3), [1, 4, 1]))
add("scale-fixed-point", "scale", "Scale by 2 about the fixed point (1, 1, 0); where does (2, 1, 0) go?", "transform",
    {"operation": {"op": "scale", "s": ["2", "2", "2"], "fixed": ["1", "1", "0"]}, "options": E, "points": [["2", "1", "0"]]},
    "point.1", point(T(1, 1, 0) * S(2, 2, 2) * T(-1, -1, 0), [2, 1, 0]))
# shear
add("shear-60", "shear", "The shear H_xy with θ = 60° (x′ = x + y·cot θ).", "transform",
    {"operation": {"op": "shear", "plane": "xy", "by": "angle", "value": "60"}, "options": E},
    "matrix", rows(H("xy", sp.cot(60 * deg))))
add("shear-30-point", "shear", "Shear (1, 1, 0) by H_xy with θ = 30°.", "transform",
    {"operation": {"op": "shear", "plane": "xy", "by": "angle", "value": "30"}, "options": E, "points": [["1", "1", "0"]]},
    "point.1", point(H("xy", sp.cot(30 * deg)), [1, 1, 0]))
add("shear-factor", "shear", "Shear (0, 0, 2) by H_xz with k = 1/2.", "transform",
    {"operation": {"op": "shear", "plane": "xz", "by": "factor", "value": "1/2"}, "options": E, "points": [["0", "0", "2"]]},
    "point.1", point(H("xz", sp.Rational(1, 2)), [0, 0, 2]))
# rotate
add("rz-30-point", "rotate", "Rotate (1, 0, 0) by 30° about z.", "transform",
    {"operation": {"op": "rotate", "axis": "z", "angle": "30"}, "options": E, "points": [["1", "0", "0"]]},
    "point.1", point(Rz(30 * deg), [1, 0, 0]))
add("rx-45-point", "rotate", "Rotate (0, 1, 1) by 45° about x.", "transform",
    {"operation": {"op": "rotate", "axis": "x", "angle": "45"}, "options": E, "points": [["0", "1", "1"]]},
    "point.1", point(Rx(45 * deg), [0, 1, 1]))
add("ry-120", "rotate", "Write Ry(120°).", "transform",
    {"operation": {"op": "rotate", "axis": "y", "angle": "120"}, "options": E},
    "matrix", rows(Ry(120 * deg)))
add("rz-asin", "rotate", "Write Rz(θ) for θ = asin(1/2), typed as asin(0.5) in degree mode.", "transform",
    {"operation": {"op": "rotate", "axis": "z", "angle": "asin(0.5)"}, "options": E},
    "matrix", rows(Rz(30 * deg)))
add("rx-minus-75", "rotate", "Write Rx(−75°).", "transform",
    {"operation": {"op": "rotate", "axis": "x", "angle": "-75"}, "options": E},
    "matrix", rows(Rx(-75 * deg)))
# euler
add("euler-zyx", "euler", "R = Rz(30°)·Ry(45°)·Rx(60°) (the lecture's ZYX).", "transform",
    {"operation": {"op": "euler", "sequence": "ZYX", "angles": ["30", "45", "60"]}, "options": E},
    "matrix", rows(Rz(30 * deg) * Ry(45 * deg) * Rx(60 * deg)))
add("euler-xyz-extrinsic", "euler", "Extrinsic x, y, z turns by 60°, 45°, 30° (the same R).", "transform",
    {"operation": {"op": "euler", "sequence": "xyz", "angles": ["60", "45", "30"]}, "options": E},
    "matrix", rows(Rz(30 * deg) * Ry(45 * deg) * Rx(60 * deg)))
add("euler-zxz", "euler", "Proper Euler ZXZ with (90°, 45°, −90°).", "transform",
    {"operation": {"op": "euler", "sequence": "Z-X-Z", "angles": ["90", "45", "-90"]}, "options": E},
    "matrix", rows(Rz(90 * deg) * Rx(45 * deg) * Rz(-90 * deg)))
# pivot
add("pivot-point", "pivot", "Rotate (2, 1, 0) by 90° about the z axis through (1, 1, 0).", "transform",
    {"operation": {"op": "pivot", "pivot": ["1", "1", "0"], "axis": ["0", "0", "1"], "angle": "90"}, "options": E, "points": [["2", "1", "0"]]},
    "point.1", point(about([0, 0, 1], 90 * deg, [1, 1, 0]), [2, 1, 0]))
add("pivot-matrix", "pivot", "The matrix of a 60° turn about z through (1, 2, 3).", "transform",
    {"operation": {"op": "pivot", "pivot": ["1", "2", "3"], "axis": ["0", "0", "1"], "angle": "60"}, "options": E},
    "matrix", rows(about([0, 0, 1], 60 * deg, [1, 2, 3])))
# arbitrary axis (the 7-matrix method)
add("seven-matrix", "arbitrary_axis", "Rotate by 60° about the axis through P1 = (1, 2, 3) and P2 = (2, 4, 5).", "transform",
    {"operation": {"op": "arbitrary_axis", "p1": ["1", "2", "3"], "p2": ["2", "4", "5"], "angle": "60"}, "options": E},
    "matrix", rows(about([1, 2, 2], 60 * deg, [1, 2, 3])))
add("seven-matrix-diagonal", "arbitrary_axis", "Rotate by 120° about the axis through (0, 0, 0) and (1, 1, 1).", "transform",
    {"operation": {"op": "arbitrary_axis", "p1": ["0", "0", "0"], "p2": ["1", "1", "1"], "angle": "120"}, "options": E},
    "matrix", rows(about([1, 1, 1], 120 * deg, [0, 0, 0])))
add("seven-matrix-point", "arbitrary_axis", "Rotate (2, 0, 0) by 90° about the line through (1, 0, 0) and (1, 0, 1).", "transform",
    {"operation": {"op": "arbitrary_axis", "p1": ["1", "0", "0"], "p2": ["1", "0", "1"], "angle": "90"}, "options": E, "points": [["2", "0", "0"]]},
    "point.1", point(about([0, 0, 1], 90 * deg, [1, 0, 0]), [2, 0, 0]))
# rodrigues
add("rodrigues-111", "rodrigues", "Rodrigues: 120° about a = (1, 1, 1).", "transform",
    {"operation": {"op": "rodrigues", "axis": ["1", "1", "1"], "angle": "120"}, "options": E},
    "matrix", rows(rodrigues([1, 1, 1], 120 * deg)))
add("rodrigues-point", "rodrigues", "Rotate (1, 2, 3) by 90° about a = (0, 0, 2).", "transform",
    {"operation": {"op": "rodrigues", "axis": ["0", "0", "2"], "angle": "90"}, "options": E, "points": [["1", "2", "3"]]},
    "point.1", point(rodrigues([0, 0, 2], 90 * deg), [1, 2, 3]))
add("rodrigues-122", "rodrigues", "Rodrigues: 90° about a = (1, 2, 2).", "transform",
    {"operation": {"op": "rodrigues", "axis": ["1", "2", "2"], "angle": "90"}, "options": E},
    "matrix", rows(rodrigues([1, 2, 2], 90 * deg)))
add("rodrigues-110-30", "rodrigues", "Rodrigues: 30° about a = (1, 1, 0).", "transform",
    {"operation": {"op": "rodrigues", "axis": ["1", "1", "0"], "angle": "30"}, "options": E},
    "matrix", rows(rodrigues([1, 1, 0], 30 * deg)))
# chain (item 1 acts first)
add("chain-rotate-then-translate", "chain", "First rotate (1, 0, 0) by 90° about z, then translate by (1, 0, 0).", "transform",
    {"operation": {"op": "chain", "items": [{"op": "rotate", "axis": "z", "angle": "90"}, {"op": "translate", "d": ["1", "0", "0"]}]}, "options": E, "points": [["1", "0", "0"]]},
    "point.1", point(T(1, 0, 0) * Rz(90 * deg), [1, 0, 0]))
add("chain-scale-then-rotate", "chain", "First scale (0, 1, 0) by 2, then rotate by 30° about x.", "transform",
    {"operation": {"op": "chain", "items": [{"op": "scale", "s": ["2", "2", "2"]}, {"op": "rotate", "axis": "x", "angle": "30"}]}, "options": E, "points": [["0", "1", "0"]]},
    "point.1", point(Rx(30 * deg) * S(2, 2, 2), [0, 1, 0]))
# inverse
add("inverse-rotation", "inverse", "Invert Rz(30°).", "transform",
    {"operation": {"op": "inverse", "of": {"op": "rotate", "axis": "z", "angle": "30"}}, "options": E},
    "matrix", rows(Rz(30 * deg).inv()))
add("inverse-translation", "inverse", "Invert T(2, −1, 3).", "transform",
    {"operation": {"op": "inverse", "of": {"op": "translate", "d": ["2", "-1", "3"]}}, "options": E},
    "matrix", rows(T(2, -1, 3).inv()))
add("inverse-scale", "inverse", "Invert S(2, 4, 5).", "transform",
    {"operation": {"op": "inverse", "of": {"op": "scale", "s": ["2", "4", "5"]}}, "options": E},
    "matrix", rows(S(2, 4, 5).inv()))
add("inverse-pivot", "inverse", "Invert the 90° turn about z through (1, 1, 0).", "transform",
    {"operation": {"op": "inverse", "of": {"op": "pivot", "pivot": ["1", "1", "0"], "axis": ["0", "0", "1"], "angle": "90"}}, "options": E},
    "matrix", rows(about([0, 0, 1], 90 * deg, [1, 1, 0]).inv()))
# decompose
add("decompose-angle", "decompose", "Decompose Rz(−30°): the rotation's signed angle.", "transform",
    {"operation": {"op": "decompose", "of": {"op": "rotate", "axis": "z", "angle": "-30"}}, "options": E},
    "angle", [sp.Integer(-30)])
add("decompose-scale", "decompose", "Decompose [[2,0,0,1],[0,3,0,2],[0,0,4,3],[0,0,0,1]]: the scale factors.", "transform",
    {"operation": {"op": "decompose", "of": {"op": "matrix", "rows": [["2", "0", "0", "1"], ["0", "3", "0", "2"], ["0", "0", "4", "3"], ["0", "0", "0", "1"]]}}, "options": E},
    "scale", [2, 3, 4])
# convert
add("convert-axis-angle", "convert", "The quaternion of 90° about z.", "rotation",
    {"operation": {"op": "convert", "from": "axis_angle", "axis": ["0", "0", "1"], "angle": "90"}, "options": E},
    "quaternion", canonical(axis_quat([0, 0, 1], 90 * deg)))
add("convert-111", "convert", "The quaternion of 120° about (1, 1, 1).", "rotation",
    {"operation": {"op": "convert", "from": "axis_angle", "axis": ["1", "1", "1"], "angle": "120"}, "options": E},
    "quaternion", canonical(axis_quat([1, 1, 1], 120 * deg)))
add("convert-normalise", "convert", "Normalise q = (1, 2, 3, 4) (x, y, z, w).", "rotation",
    {"operation": {"op": "convert", "from": "quaternion", "q": ["1", "2", "3", "4"]}, "options": E},
    "quaternion", [sp.Integer(c) / sp.sqrt(30) for c in (1, 2, 3, 4)])
add("convert-matrix-euler", "convert", "The ZYX Euler angles of Rz(90°).", "rotation",
    {"operation": {"op": "convert", "from": "matrix", "rows": [["0", "-1", "0"], ["1", "0", "0"], ["0", "0", "1"]], "to_sequence": "ZYX"}, "options": E},
    "euler", [90, 0, 0])
add("convert-euler-quat", "convert", "The quaternion of ZYX Euler angles (30°, 0, 0).", "rotation",
    {"operation": {"op": "convert", "from": "euler", "sequence": "ZYX", "angles": ["30", "0", "0"]}, "options": E},
    "quaternion", canonical(axis_quat([0, 0, 1], 30 * deg)))
add("convert-axis-matrix", "convert", "The rotation matrix of 60° about z.", "rotation",
    {"operation": {"op": "convert", "from": "axis_angle", "axis": ["0", "0", "1"], "angle": "60"}, "options": E},
    "rotation", rows(Rz(60 * deg)[:3, :3]))
# algebra
add("hamilton-product", "algebra", "p·q for p = (1, 2, 3, 4), q = (5, 6, 7, 8) (x, y, z, w).", "rotation",
    {"operation": {"op": "algebra", "kind": "product", "p": ["1", "2", "3", "4"], "q": ["5", "6", "7", "8"]}, "options": E},
    "product", ham([1, 2, 3, 4], [5, 6, 7, 8]))
add("lecture-product", "algebra", "The lecture's qq′ for q = (1, 2, 3, 4), q′ = (5, 6, 7, 8): Hamilton's q′·q.", "rotation",
    {"operation": {"op": "algebra", "kind": "lecture_product", "p": ["1", "2", "3", "4"], "q": ["5", "6", "7", "8"]}, "options": E},
    "lecture_product", ham([5, 6, 7, 8], [1, 2, 3, 4]))
add("quaternion-inverse", "algebra", "q⁻¹ for q = (1, 2, 0, 2): q*/|q|².", "rotation",
    {"operation": {"op": "algebra", "kind": "inverse", "q": ["1", "2", "0", "2"]}, "options": E},
    "inverse", [sp.Rational(-1, 9), sp.Rational(-2, 9), 0, sp.Rational(2, 9)])
add("quaternion-log", "algebra", "log q for q = (0, 0, √2/2, √2/2).", "rotation",
    {"operation": {"op": "algebra", "kind": "log", "q": ["0", "0", "sqrt(2)/2", "sqrt(2)/2"]}, "options": E},
    "log", [0, 0, sp.pi / 4, 0])
add("quaternion-rotate", "algebra", "Rotate v = (1, 0, 0) by q = (0, 0, √2/2, √2/2): q v q*.", "rotation",
    {"operation": {"op": "algebra", "kind": "rotate", "q": ["0", "0", "sqrt(2)/2", "sqrt(2)/2"], "v": ["1", "0", "0"]}, "options": E},
    "rotated", ham(ham([0, 0, sp.sqrt(2) / 2, sp.sqrt(2) / 2], [1, 0, 0, 0]), [0, 0, -sp.sqrt(2) / 2, sp.sqrt(2) / 2])[:3])
add("quaternion-magnitude", "algebra", "|q| for q = (1, 2, 3, 4).", "rotation",
    {"operation": {"op": "algebra", "kind": "magnitude", "q": ["1", "2", "3", "4"]}, "options": E},
    "norm", [sp.sqrt(30)])
# interpolate (SLERP of two keyframes about z)
add("slerp-half", "interpolate", "SLERP from 0° to 90° about z, at t = 1/2.", "interpolation",
    {"operation": {"keys": [{"kind": "axis_angle", "axis": ["0", "0", "1"], "angle": "0"}, {"kind": "axis_angle", "axis": ["0", "0", "1"], "angle": "90"}], "t": "1/2"}, "options": E},
    "q.slerp", axis_quat([0, 0, 1], 45 * deg))
add("slerp-quarter", "interpolate", "SLERP from 0° to 120° about z, at t = 1/4.", "interpolation",
    {"operation": {"keys": [{"kind": "axis_angle", "axis": ["0", "0", "1"], "angle": "0"}, {"kind": "axis_angle", "axis": ["0", "0", "1"], "angle": "120"}], "t": "0.25"}, "options": E},
    "q.slerp", axis_quat([0, 0, 1], 30 * deg))

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "homework.json")
with open(out, "w", encoding="utf-8") as f:
    json.dump({"generator": "tests/reference/make_homework.py", "sympy": sp.__version__, "problems": problems}, f, ensure_ascii=False, indent=1)
print(f"{len(problems)} problems across {len({p['panel'] for p in problems})} panels -> {out}")
