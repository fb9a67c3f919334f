#!/usr/bin/env python3
"""Reference vectors for quaternions typed scalar first (the conventions bar on w, x, y, z): random
rotations as scipy prints them with as_quat(scalar_first=True) — the text a student pastes from
`print(r.as_quat(scalar_first=True))` and from `repr` — with scipy's as_matrix() for each, and
the same quaternion scalar last, so the Rust test can check that a w-first paste gives scipy's
matrix and that the checker judges scipy's w-first output right when the bar says w, x, y, z.

Run:  python3 -m venv .venv && .venv/bin/pip install -r requirements.txt
      .venv/bin/python make_scalar_first_vectors.py > scalar_first.json
"""
import json

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

rng = np.random.default_rng(2031)
cases = []
rots = Rotation.random(100, random_state=rng)
for k, r in enumerate(rots):
    wxyz = r.as_quat(scalar_first=True)
    # Half of them as NumPy prints an array, half as its repr (array([...])).
    np.set_printoptions(precision=17, floatmode="unique")
    text = str(wxyz) if k % 2 == 0 else repr(wxyz)
    cases.append({
        "paste": text,
        "wxyz": [float(c) for c in wxyz],
        "xyzw": [float(c) for c in r.as_quat()],
        "matrix": [[float(c) for c in row] for row in r.as_matrix()],
    })
print(json.dumps({"scipy": scipy.__version__, "numpy": np.__version__, "cases": cases}, indent=1))
