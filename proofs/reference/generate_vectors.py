#!/usr/bin/env python3
"""Writes se3_vectors.json: SE(3) exp, log, adjoint and Jacobians from three peers that
nobody in this project wrote (Pinocchio, Modern Robotics, pytransform3d), for the Rust
tests in tests/peer_reference_vectors.rs to compare with.

Usage (from the repository root):
    python3 -m venv proofs/reference/.venv
    proofs/reference/.venv/bin/pip install -r proofs/reference/requirements.txt
    proofs/reference/.venv/bin/python proofs/reference/generate_vectors.py

Tangent orders: Pinocchio uses [v; w] (as screwkin does); Modern Robotics and
pytransform3d use [w; v]. Every vector is stored in the order of the peer that produced
it, and the key says which ("_vw" or "_wv"); the Rust test converts.
"""

import json
import math
import pathlib

import modern_robotics as mr
import numpy as np
import pinocchio as pin
import pytransform3d.transformations as pt

SEED = 20131212
HERE = pathlib.Path(__file__).resolve().parent


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def tangents(rng):
    """[v; w] tangents: edge angles (0, 1e-12, each branch threshold of screwkin and one
    ulp either side, pi - 1e-6) along fixed and random axes, then random ones."""
    series, log_branch = 0.5, 2.0 * math.pi / 3.0
    angles = [0.0, 1e-12, 1e-6]
    for t in (series, log_branch):
        angles += [np.nextafter(t, 0.0), t, np.nextafter(t, 4.0)]
    angles += [1.0, 2.5, math.pi - 1e-6]
    axes = [unit([1, 0, 0]), unit([0, 1, 0]), unit([0, 0, 1]), unit([1, 2, 3])]
    out = []
    for a in angles:
        for w in axes:
            v = rng.uniform(-2.0, 2.0, 3)
            out.append(np.concatenate([v, a * w]))
    # pure translations
    for _ in range(4):
        out.append(np.concatenate([rng.uniform(-2.0, 2.0, 3), np.zeros(3)]))
    for _ in range(240):
        w = unit(rng.normal(size=3)) * rng.uniform(0.0, math.pi - 1e-3)
        out.append(np.concatenate([rng.uniform(-2.0, 2.0, 3), w]))
    return out


def vw_to_wv(x):
    return np.concatenate([x[3:], x[:3]])


def perm_vw_to_wv(m):
    """A 6x6 matrix in [v; w] order rewritten in [w; v] order."""
    p = np.block([[np.zeros((3, 3)), np.eye(3)], [np.eye(3), np.zeros((3, 3))]])
    return p @ m @ p


def rows(m):
    return [[float(x) for x in r] for r in np.asarray(m)]


def main():
    rng = np.random.default_rng(SEED)
    cases = []
    for xi in tangents(rng):
        motion = pin.Motion(xi[:3], xi[3:])
        g_pin = pin.exp6(motion)
        T_pin = g_pin.homogeneous
        xi_wv = vw_to_wv(xi)
        T_mr = mr.MatrixExp6(mr.VecTose3(xi_wv))
        T_pt = pt.transform_from_exponential_coordinates(xi_wv)
        case = {
            "tangent_vw": [float(x) for x in xi],
            "exp_pinocchio": rows(T_pin),
            "exp_modern_robotics": rows(T_mr),
            "exp_pytransform3d": rows(T_pt),
            "adjoint_vw_pinocchio": rows(g_pin.action),
            "adjoint_wv_modern_robotics": rows(mr.Adjoint(T_mr)),
            "right_jacobian_vw_pinocchio": rows(pin.Jexp6(motion)),
            "left_jacobian_wv_pytransform3d": rows(pt.left_jacobian_SE3(xi_wv)),
            "left_jacobian_inverse_wv_pytransform3d": rows(pt.left_jacobian_SE3_inv(xi_wv)),
        }
        cases.append(case)

    # Logarithms of random motions (rotation angle below pi - 1e-3, where all three peers
    # are accurate; screwkin's own accuracy near pi is checked by its law suite).
    logs = []
    for _ in range(200):
        w = unit(rng.normal(size=3)) * rng.uniform(0.0, math.pi - 1e-3)
        R = pin.exp3(w)
        p = rng.uniform(-2.0, 2.0, 3)
        T = np.eye(4)
        T[:3, :3] = R
        T[:3, 3] = p
        g = pin.SE3(R, p)
        logs.append(
            {
                "matrix": rows(T),
                "log_vw_pinocchio": [float(x) for x in pin.log6(g).vector],
                "log_wv_modern_robotics": [float(x) for x in mr.se3ToVec(mr.MatrixLog6(T))],
                "log_wv_pytransform3d": [float(x) for x in pt.exponential_coordinates_from_transform(T)],
                "log_jacobian_vw_pinocchio": rows(pin.Jlog6(g)),
            }
        )

    out = {
        "description": "SE(3) reference vectors from peers; see generate_vectors.py",
        "seed": SEED,
        "peers": {
            "pinocchio": pin.__version__,
            "modern_robotics": "1.1.1",
            "pytransform3d": __import__("pytransform3d").__version__,
            "numpy": np.__version__,
        },
        "cases": cases,
        "logs": logs,
    }
    path = HERE / "se3_vectors.json"
    path.write_text(json.dumps(out, separators=(",", ":")) + "\n")
    print(f"wrote {len(cases)} exp cases and {len(logs)} log cases to {path}")


if __name__ == "__main__":
    main()
