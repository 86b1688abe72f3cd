#!/usr/bin/env python3
"""TRAC-IK on the targets of `screwkin ik-bench` (the same poses, the same seed configuration).

    python3 peers/trac_ik/bench.py URDF BASE TIP TARGETS_CSV OUT_DIR [--timeout-ms 5] [--epsilon 1e-5]

For each of TRAC-IK's solve types (Speed, Distance, Manip1, Manip2) it solves every target
of TARGETS_CSV (written by `screwkin ik-bench`) from zeros moved into the limits, and writes
OUT_DIR/trac_ik_<type>.csv: `index,claimed,seconds,q0..` (the angles it returned, or the seed
when it returned none). `screwkin ik-bench --peer` then judges them with screwkin's forward
kinematics, at the same tolerance, within the URDF's limits. The time of each call is
measured around the Python call, and the cost of the Python boundary is measured as the
median time of a call that returns at once (TRAC-IK's FK of one configuration) and written to
OUT_DIR/trac_ik_boundary.csv, so that a report can say what it takes off, with the joint
limits as TRAC-IK reads them. It also writes OUT_DIR/kdl_fk.csv: KDL's forward kinematics
(through TRAC-IK's `fk`) of every target's configuration, `index,x,y,z,r00,...,r22`, which
the report compares with screwkin's.

Needs `pytracik==0.0.3` and `numpy` (peers/trac_ik/requirements.txt, to install into a
virtual environment).
"""
import argparse
import csv
import sys
import time
from pathlib import Path

import numpy as np
from trac_ik import TracIK

SOLVE_TYPES = ["Speed", "Distance", "Manip1", "Manip2"]


def quaternion_to_matrix(w, x, y, z):
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("urdf")
    ap.add_argument("base")
    ap.add_argument("tip")
    ap.add_argument("targets")
    ap.add_argument("out")
    ap.add_argument("--timeout-ms", type=float, default=5.0)
    ap.add_argument("--epsilon", type=float, default=1e-5)
    a = ap.parse_args()
    rows = list(csv.DictReader(open(a.targets)))
    if not rows:
        print("bench.py: no targets", file=sys.stderr)
        return 1
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    boundary = None
    for solve_type in SOLVE_TYPES:
        ik = TracIK(a.base, a.tip, a.urdf, timeout=a.timeout_ms / 1000.0, epsilon=a.epsilon,
                    solver_type=solve_type)
        lower, upper = ik.joint_limits
        n = ik.dof
        given = sum(1 for k in rows[0] if k[:1] == "q" and k[1:].isdigit())
        if given != n:
            print(f"bench.py: the targets have {given} joint values, TRAC-IK's chain {n}", file=sys.stderr)
            return 1
        seed = np.clip(np.zeros(n), lower, upper)
        if boundary is None:
            # The Python boundary: the median of 1000 FK calls of one configuration.
            ts = []
            for _ in range(1000):
                t0 = time.perf_counter()
                ik.fk(seed)
                ts.append(time.perf_counter() - t0)
            boundary = float(np.median(ts))
            with open(out / "trac_ik_boundary.csv", "w") as f:
                f.write("what,seconds\n")
                f.write(f"median fk call through python,{boundary!r}\n")
                f.write("lower limits as TRAC-IK reads them," + " ".join(repr(float(x)) for x in lower) + "\n")
                f.write("upper limits as TRAC-IK reads them," + " ".join(repr(float(x)) for x in upper) + "\n")
        with open(out / f"trac_ik_{solve_type.lower()}.csv", "w") as f:
            f.write("index,claimed,seconds," + ",".join(f"q{i}" for i in range(n)) + "\n")
            for k, r in enumerate(rows):
                p = np.array([float(r["x"]), float(r["y"]), float(r["z"])])
                rot = quaternion_to_matrix(float(r["qw"]), float(r["qx"]), float(r["qy"]),
                                           float(r["qz"]))
                t0 = time.perf_counter()
                q = ik.ik(p, rot, seed)
                dt = time.perf_counter() - t0
                claimed = q is not None
                q = seed if q is None else np.asarray(q)
                f.write(f"{r['index']},{int(claimed)},{dt!r}," + ",".join(repr(float(x)) for x in q) + "\n")
        print(f"bench.py: {solve_type} done ({len(rows)} targets)", file=sys.stderr)
    with open(out / "kdl_fk.csv", "w") as f:
        f.write("index,x,y,z," + ",".join(f"r{i}{j}" for i in range(3) for j in range(3)) + "\n")
        for r in rows:
            q = np.array([float(r[f"q{i}"]) for i in range(n)])
            p, rot = ik.fk(q)
            f.write(r["index"] + "," + ",".join(repr(float(x)) for x in list(p) + list(np.ravel(rot))) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
