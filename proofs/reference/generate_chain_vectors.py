#!/usr/bin/env python3
"""Writes chain_vectors.json: forward kinematics and Jacobians of serial chains from Modern
Robotics (FKinSpace, FKinBody, JacobianSpace, JacobianBody), for tests/chain.rs.

Chains: the Robonova-I right leg of the thesis (cm, eqs. [13], [14]) and random chains of 3
to 7 joints (revolute with probability 0.75, else prismatic) with random home poses. Modern
Robotics' screw axes and Jacobians are in the [w; v] order; they are stored as it gives them
(keys ending "_wv").

Usage: proofs/reference/.venv/bin/python proofs/reference/generate_chain_vectors.py
"""

import json
import pathlib

import modern_robotics as mr
import numpy as np

SEED = 20130905
HERE = pathlib.Path(__file__).resolve().parent


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def screw(kind, axis, point):
    if kind == "revolute":
        return np.concatenate([axis, -np.cross(axis, point)])
    return np.concatenate([np.zeros(3), axis])


def rows(m):
    return [[float(x) for x in r] for r in np.asarray(m)]


def chain_case(name, joints, M, rng, n_configs):
    S = np.array([screw(j["kind"], np.array(j["axis"]), np.array(j["point"])) for j in joints]).T
    B = mr.Adjoint(mr.TransInv(M)) @ S
    configs = []
    for _ in range(n_configs):
        theta = rng.uniform(-np.pi, np.pi, len(joints))
        for i, j in enumerate(joints):
            if j["kind"] == "prismatic":
                theta[i] = rng.uniform(-5.0, 5.0)
        configs.append(
            {
                "theta": [float(x) for x in theta],
                "fk_space": rows(mr.FKinSpace(M, S, theta)),
                "fk_body": rows(mr.FKinBody(M, B, theta)),
                "jacobian_space_wv": rows(mr.JacobianSpace(S, theta)),
                "jacobian_body_wv": rows(mr.JacobianBody(B, theta)),
            }
        )
    return {"name": name, "joints": joints, "home": rows(M), "configs": configs}


def main():
    rng = np.random.default_rng(SEED)
    leg = [
        {"kind": "revolute", "axis": [0.0, 1.0, 0.0], "point": [2.5, 0.0, 0.0]},
        {"kind": "revolute", "axis": [1.0, 0.0, 0.0], "point": [2.5, 0.0, -4.0]},
        {"kind": "revolute", "axis": [1.0, 0.0, 0.0], "point": [2.5, 2.9, -10.0]},
        {"kind": "revolute", "axis": [1.0, 0.0, 0.0], "point": [2.5, 0.0, -15.0]},
        {"kind": "revolute", "axis": [0.0, 1.0, 0.0], "point": [2.5, 0.0, -19.0]},
    ]
    M = np.eye(4)
    M[:3, 3] = [2.5, 0.0, -19.0]
    chains = [chain_case("robonova right leg", leg, M, rng, 60)]
    for c in range(12):
        n = int(rng.integers(3, 8))
        joints = []
        for _ in range(n):
            kind = "revolute" if rng.uniform() < 0.75 else "prismatic"
            joints.append(
                {
                    "kind": kind,
                    "axis": [float(x) for x in unit(rng.normal(size=3))],
                    "point": [float(x) for x in rng.uniform(-20.0, 20.0, 3)],
                }
            )
        w = unit(rng.normal(size=3)) * rng.uniform(0, np.pi)
        M = mr.MatrixExp6(mr.VecTose3(np.concatenate([w, rng.uniform(-20, 20, 3)])))
        chains.append(chain_case(f"random chain {c}", joints, M, rng, 12))
    out = {"description": "Modern Robotics FK and Jacobians; see generate_chain_vectors.py", "seed": SEED, "modern_robotics": "1.1.1", "chains": chains}
    path = HERE / "chain_vectors.json"
    path.write_text(json.dumps(out, separators=(",", ":")) + "\n")
    print(f"wrote {len(chains)} chains to {path}")


if __name__ == "__main__":
    main()
