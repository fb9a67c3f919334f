"""The lecture's constructions in sympy, exactly, for the homework sets' generators
(make_homework.py, make_homework_own_numbers.py): rotation matrices, translation, scale and
shear, Rodrigues' formula, a rotation about a pivot, Hamilton's product, the quaternion of an
axis and an angle, and the problem list with each answer as sympy's exact form (text) and its
value correctly rounded to f64.
"""
import sympy as sp

deg = sp.pi / 180


def Rx(t):
    c, s = sp.cos(t), sp.sin(t)
    return sp.Matrix([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]])


def Ry(t):
    c, s = sp.cos(t), sp.sin(t)
    return sp.Matrix([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]])


def Rz(t):
    c, s = sp.cos(t), sp.sin(t)
    return sp.Matrix([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


def T(x, y, z):
    m = sp.eye(4)
    m[0, 3], m[1, 3], m[2, 3] = x, y, z
    return m


def S(x, y, z):
    return sp.diag(x, y, z, 1)


def H(plane, k):
    """x' = x + k*y for 'xy' (the row of the first letter, the column of the second)."""
    m = sp.eye(4)
    i, j = "xyz".index(plane[0]), "xyz".index(plane[1])
    m[i, j] = k
    return m


def rodrigues(axis, t):
    a = sp.Matrix(axis)
    u = a / sp.sqrt(a.dot(a))
    K = sp.Matrix([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    R3 = sp.eye(3) * sp.cos(t) + (1 - sp.cos(t)) * (u * u.T) + sp.sin(t) * K
    m = sp.eye(4)
    m[:3, :3] = R3
    return m


def about(axis, t, p):
    return T(*p) * rodrigues(axis, t) * T(*[-c for c in p])


def ham(p, q):
    """Hamilton's product p*q of quaternions stored x, y, z, w."""
    px, py, pz, pw = p
    qx, qy, qz, qw = q
    return [
        pw * qx + px * qw + py * qz - pz * qy,
        pw * qy - px * qz + py * qw + pz * qx,
        pw * qz + px * qy - py * qx + pz * qw,
        pw * qw - px * qx - py * qy - pz * qz,
    ]


def axis_quat(axis, t):
    a = sp.Matrix(axis)
    u = a / sp.sqrt(a.dot(a))
    s = sp.sin(t / 2)
    return [u[0] * s, u[1] * s, u[2] * s, sp.cos(t / 2)]


def canonical(q):
    return q if sp.N(q[3], 50) >= 0 else [-c for c in q]


def point(m, p):
    return list(m * sp.Matrix([*p, 1]))


def rows(m):
    return [[m[i, j] for j in range(m.shape[1])] for i in range(m.shape[0])]


def s3(x):
    return [str(c) for c in x]


problems = []


def add(pid, panel, problem, half, request, key, answer):
    flat = [sp.nsimplify(sp.simplify(c)) if not isinstance(c, list) else c for c in answer]
    exact = [[sp.simplify(c) for c in r] for r in flat] if isinstance(flat[0], list) else [sp.simplify(c) for c in flat]
    def value(c):
        return float(sp.N(c, 60))
    def text(c):
        return str(c)
    if isinstance(exact[0], list):
        values = [[value(c) for c in r] for r in exact]
        texts = [[text(c) for c in r] for r in exact]
    else:
        values = [value(c) for c in exact]
        texts = [text(c) for c in exact]
    problems.append({"id": pid, "panel": panel, "problem": problem, "half": half, "request": request,
                     "key": key, "exact": texts, "values": values})


