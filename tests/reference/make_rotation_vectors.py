#!/usr/bin/env python3
"""Reference vectors for rotation representations, from scipy.spatial.transform.Rotation.

* quat_to_euler: random unit quaternions → as_euler for all 24 conventions (radians), plus exact
  gimbal locks built with from_euler (scipy sets the third angle to 0 there, as we do).
* euler_to_quat: from_euler → as_quat(canonical=True).
* matrix_to_quat: as_matrix of random rotations (and near-180° ones, trace ≈ −1) →
  from_matrix(...).as_quat(canonical=True).
* quat_to_rotvec: as_rotvec.
* slerp: scipy.spatial.transform.Slerp over two keyframes at times 0 and 1 (scipy always takes
  the shortest path), sampled at several t; compared up to sign.

Quaternions are scalar-last (x, y, z, w), scipy's default and ours.

Run:  python3 -m venv .venv && .venv/bin/pip install -r requirements.txt
      .venv/bin/python make_rotation_vectors.py > rotations.json
"""
import json
import sys
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation, Slerp

rng = np.random.default_rng(4242)


def seqs():
    out = []
    for intrinsic in (True, False):
        for a in "xyz":
            for b in "xyz":
                for c in "xyz":
                    if a != b and b != c:
                        s = a + b + c
                        out.append(s.upper() if intrinsic else s)
    return out


def main():
    quats = Rotation.random(40, random_state=rng).as_quat()
    quat_to_euler = []
    euler_to_quat = []
    for seq in seqs():
        proper = seq[0].lower() == seq[2].lower()
        for q in quats:
            angles = Rotation.from_quat(q).as_euler(seq)
            quat_to_euler.append({"sequence": seq, "q": list(q), "angles": list(angles), "gimbal": False})
        locks = [0.0, np.pi] if proper else [np.pi / 2, -np.pi / 2]
        for middle in locks:
            q = Rotation.from_euler(seq, [0.4, middle, -1.1]).as_quat()
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                angles = Rotation.from_quat(q).as_euler(seq)
            quat_to_euler.append({"sequence": seq, "q": list(q), "angles": list(angles), "gimbal": True})
        for _ in range(5):
            a = list(np.round(rng.uniform(-180, 180, 3), 3))
            euler_to_quat.append({"sequence": seq, "angles_deg": [repr(float(x)) for x in a],
                                  "q": list(Rotation.from_euler(seq, a, degrees=True).as_quat(canonical=True))})

    rots = list(Rotation.random(200, random_state=rng))
    # Near 180°: trace close to −1, where the trace-based formula alone would fail.
    for axis in rng.normal(size=(20, 3)):
        axis /= np.linalg.norm(axis)
        rots.append(Rotation.from_rotvec(axis * (np.pi - rng.uniform(0, 1e-6))))
    matrix_to_quat = [{"rows": r.as_matrix().tolist(), "q": list(r.as_quat(canonical=True))} for r in rots]
    quat_to_rotvec = [{"q": list(r.as_quat()), "rotvec": list(r.as_rotvec())} for r in rots[:100]]

    slerp = []
    ts = [0.0, 0.1, 0.25, 0.5, 0.73, 0.9, 1.0]
    for _ in range(40):
        keys = Rotation.random(2, random_state=rng)
        slerp.append({"keys": keys.as_quat().tolist(), "t": ts, "q": Slerp([0.0, 1.0], keys)(ts).as_quat().tolist()})
    # Nearly equal keyframes: 1e-9 rad apart.
    for _ in range(5):
        a = Rotation.random(random_state=rng)
        b = Rotation.from_rotvec(rng.normal(size=3) * 1e-9) * a
        keys = Rotation.concatenate([a, b])
        slerp.append({"keys": keys.as_quat().tolist(), "t": ts, "q": Slerp([0.0, 1.0], keys)(ts).as_quat().tolist()})

    json.dump({
        "generator": "tests/reference/make_rotation_vectors.py",
        "oracles": {"scipy": scipy.__version__, "numpy": np.__version__},
        "quat_to_euler": quat_to_euler,
        "euler_to_quat": euler_to_quat,
        "matrix_to_quat": matrix_to_quat,
        "quat_to_rotvec": quat_to_rotvec,
        "slerp": slerp,
    }, sys.stdout)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
