#!/usr/bin/python3
"""Generates tests/data/curve_reference.json: cubic spline interpolants computed by SciPy, the
independent reference for easytoy::interpolate() (tests/core/curve_test.cpp).

  open curves:   scipy.interpolate.make_interp_spline(u, Q, k=3, bc_type=([(1, d0)], [(1, d1)]))
                 (clamped knots {0,0,0,0,u1..u(n-2),1,1,1,1} and prescribed end derivatives)
  closed curves: make_interp_spline(u + [1], Q + [Q0], k=3, bc_type='periodic')

Run from anywhere:  /usr/bin/python3 tests/data/gen_curve_reference.py   (Debian: apt-get install python3-scipy)
The output is committed; the tests do not need SciPy.
"""
import json
import math
import os

import numpy as np
import scipy
from scipy.interpolate import make_interp_spline


def chord_params(pts, closed):
    p = np.asarray(pts, dtype=float)
    q = np.vstack([p, p[:1]]) if closed else p
    d = np.sqrt(((q[1:] - q[:-1]) ** 2).sum(axis=1))
    acc = np.concatenate([[0.0], np.cumsum(d)])
    u = acc / acc[-1]
    u = u[:-1] if closed else u
    u[0] = 0.0
    if not closed:
        u[-1] = 1.0
    return [float(x) for x in u]


def sample_params(params, closed):
    us = set(float(x) for x in np.linspace(0.0, 1.0, 101))
    us.update(params)
    us.update(0.5 * (a + b) for a, b in zip(params[:-1], params[1:]))
    return sorted(us)


def case_open(name, pts, d0, d1):
    u = chord_params(pts, False)
    spl = make_interp_spline(np.array(u), np.array(pts, dtype=float), k=3,
                             bc_type=([(1, np.array(d0, dtype=float))], [(1, np.array(d1, dtype=float))]))
    return finish(name, False, pts, u, spl, {"start_derivative": list(map(float, d0)), "end_derivative": list(map(float, d1))})


def case_closed(name, pts):
    u = chord_params(pts, True)
    x = np.array(u + [1.0])
    y = np.array(pts + [pts[0]], dtype=float)
    spl = make_interp_spline(x, y, k=3, bc_type="periodic")
    return finish(name, True, pts, u, spl, {})


def finish(name, closed, pts, u, spl, extra):
    us = sample_params(u, closed)
    arr = np.array(us)
    case = {
        "name": name,
        "closed": closed,
        "points": [[float(a), float(b)] for a, b in pts],
        "params": u,
        "knots": [float(t) for t in spl.t],
        "coefficients": [[float(a), float(b)] for a, b in spl.c],
        "u": us,
        "value": [[float(a), float(b)] for a, b in spl(arr)],
        "d1": [[float(a), float(b)] for a, b in spl(arr, 1)],
        "d2": [[float(a), float(b)] for a, b in spl(arr, 2)],
    }
    case.update(extra)
    return case


def main():
    rng = np.random.RandomState(20240607)
    cases = []
    cases.append(case_open("open_2_points", [[0.0, 0.0], [30.0, 10.0]], [40.0, 0.0], [20.0, 30.0]))
    cases.append(case_open("open_3_points", [[0.0, 0.0], [12.0, 9.0], [30.0, -4.0]], [25.0, 25.0], [40.0, -10.0]))
    wave = []
    xs = np.cumsum(rng.uniform(2.0, 12.0, 12))
    for x in xs:
        wave.append([float(x), float(15.0 * math.sin(x / 11.0))])
    cases.append(case_open("open_wave_12", wave, [60.0, 80.0], [90.0, -30.0]))
    walk = [[0.0, 0.0]]
    for _ in range(29):
        step = rng.uniform(1.0, 9.0)
        ang = rng.uniform(-math.pi, math.pi)
        walk.append([walk[-1][0] + step * math.cos(ang), walk[-1][1] + step * math.sin(ang)])
    cases.append(case_open("open_random_walk_30", walk, [-50.0, 120.0], [10.0, 70.0]))

    cases.append(case_closed("closed_3_points", [[0.0, 0.0], [40.0, 5.0], [15.0, 30.0]]))
    blob = [[0.0, -60.0], [45.0, -40.0], [50.0, 10.0], [0.0, 40.0], [-50.0, 10.0], [-45.0, -40.0], [-20.0, -55.0]]
    cases.append(case_closed("closed_blob_7", blob))
    star = []
    for i in range(20):
        a = 2.0 * math.pi * i / 20.0
        r = 40.0 if i % 2 == 0 else 18.0
        star.append([r * math.cos(a), r * math.sin(a)])
    cases.append(case_closed("closed_star_20", star))
    angles = np.sort(rng.uniform(0.0, 2.0 * math.pi, 40))
    radial = [[float((30.0 + rng.uniform(-8.0, 8.0)) * math.cos(a)), float((30.0 + rng.uniform(-8.0, 8.0)) * math.sin(a))]
              for a in angles]
    cases.append(case_closed("closed_random_40", radial))

    out = {
        "generator": "tests/data/gen_curve_reference.py",
        "scipy_version": scipy.__version__,
        "numpy_version": np.__version__,
        "cases": cases,
    }
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "curve_reference.json")
    # One line per field: readable diffs without a line per number. Python writes the shortest
    # repr that round-trips, so the doubles are exact.
    with open(path, "w") as f:
        f.write("{\n")
        for key in ("generator", "scipy_version", "numpy_version"):
            f.write(" %s: %s,\n" % (json.dumps(key), json.dumps(out[key])))
        f.write(' "cases": [\n')
        for n, case in enumerate(out["cases"]):
            fields = ["  %s: %s" % (json.dumps(k), json.dumps(v)) for k, v in case.items()]
            f.write(" {\n" + ",\n".join(fields) + "\n }" + ("," if n + 1 < len(out["cases"]) else "") + "\n")
        f.write(" ]\n}\n")
    print("wrote", path, "with", len(cases), "cases")


if __name__ == "__main__":
    main()
