#!/usr/bin/env python3
"""Lemma nonrecursive (proofs/lemmas/nonrecursive.md): the foot error of the thesis's
non-recursive two-joint method (4.2.3, 4.2.4; one pass with the home orientation as the
desired one) as a formula of the geometry and the target, proved in general and then
evaluated on the thesis's inputs, where it must give the printed digits.

In the sagittal plane (coordinates (y, z)) let h be the hip-pitch axis point, K0 and F0 the
home knee and foot points, L1 = |K0 - h|, L2 = |F0 - K0|, t the target, d = K0 - F0.
The pass asks the knee for k_a = t + d; PK1 (least squares when |k_a - h| != L1) puts it at
K = h + L1 (k_a - h) / |k_a - h|; the knee PK1 then puts the foot at F = K + L2 (t - K) / |t - K|.
Claim: |t - F| = | |t - K| - L2 |, and the printed relative error is |t - F| / |t - F0|.

The model's points are read from the Rust constants (src/robonova/model.rs) and the targets and the
printed values from experiments/thesis_reference.json, so that neither can drift."""

import json
import pathlib
import re

import sympy as sp
from common import check, finish

root = pathlib.Path(__file__).resolve().parents[2]

# General: t - F = (t - K)(1 - L2/n) with n = |t - K| > 0, so |t - F|^2 = (n - L2)^2.
ty, tz, ky, kz, L2 = sp.symbols("ty tz ky kz L2", real=True)
n = sp.sqrt((ty - ky) ** 2 + (tz - kz) ** 2)
fy = ky + L2 * (ty - ky) / n
fz = kz + L2 * (tz - kz) / n
lhs = (ty - fy) ** 2 + (tz - fz) ** 2
check("|t - F|^2 = (|t - K| - L2)^2", sp.simplify(lhs - (n - L2) ** 2) == 0)
check("control: |t - F|^2 != (|t - K| + L2)^2", sp.simplify(lhs - (n + L2) ** 2) != 0)

# The model: joint points of the right leg, in order (hip roll, hip pitch, knee, ankle
# pitch, ankle roll), and the foot's home position.
robots = (root / "src/robonova/model.rs").read_text()
points = [
    [sp.Rational(x) for x in re.findall(r"-?\d+\.\d+", p)]
    for p in re.findall(r"point: \[(-?\d[^\]]*)\]", robots)
]
foot = [sp.Rational(x) for x in re.findall(
    r"-?\d+\.\d+", re.search(r"RIGHT_FOOT_HOME_CM: \[f64; 3\] = \[([^\]]+)\]", robots).group(1))]
check("the model has five joint points", len(points) == 5)
yz = lambda p: sp.Matrix([p[1], p[2]])
h, k0, f0 = yz(points[1]), yz(points[2]), yz(foot)
l1, l2 = (k0 - h).norm(), (f0 - k0).norm()


def predicted_error(t):
    ka = t + (k0 - f0)
    k = h + l1 * (ka - h) / (ka - h).norm()
    return sp.Abs((t - k).norm() - l2), (t - f0).norm()


ref = json.loads((root / "experiments/thesis_reference.json").read_text())
rows = ref["rows"]


def printed(section, quantity):
    for r in rows:
        if r["section"] == section and r["quantity"] == quantity:
            return r["printed"][0]
    raise KeyError((section, quantity))


def matches(value, text):
    """Whether value, rounded to the printed decimals, is the printed number."""
    decimals = len(text.split(".")[1]) if "." in text else 0
    return sp.N(value, 30).round(decimals) == sp.Float(text, 30).round(decimals)


for section in ["4.2.3", "4.2.4"]:
    t = yz([sp.Rational(str(x)) for x in ref["inputs"][f"{section} target"]])
    e, dist = predicted_error(t)
    e_text = printed(section, "position error (cm)")
    r_text = printed(section, "relative error (%)")
    print(f"   {section}: predicted error {sp.N(e, 12)} cm (printed {e_text}), "
          f"relative {sp.N(100 * e / dist, 12)} % (printed {r_text})")
    check(f"{section}: the formula gives the printed error {e_text} cm", matches(e, e_text))
    check(f"{section}: e / |t - F0| gives the printed {r_text} %", matches(100 * e / dist, r_text))
    # Control: without the knee's least-squares step (K the exact circle point) the formula
    # would not give the printed value.
    check(f"control {section}: the error is not |k_a - h| - L1",
          not matches(sp.Abs(((t + (k0 - f0)) - h).norm() - l1), e_text))
finish()
