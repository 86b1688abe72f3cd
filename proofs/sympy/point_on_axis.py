#!/usr/bin/env python3
"""Lemma point_on_axis (proofs/lemmas/point_on_axis.md): a point r on the axis of the revolute
twist xi = (-w x r, w) [15] is not moved by exp(xi^ theta) [7], for every theta; and the
screw property the thesis uses in 4.1.3 and 4.3 follows."""

import sympy as sp
from common import check, finish, rodrigues, zero_modulo

w1, w2, w3, r1, r2, r3, c, s, th, lam = sp.symbols("w1 w2 w3 r1 r2 r3 c s theta lambda", real=True)
w = sp.Matrix([w1, w2, w3])
r = sp.Matrix([r1, r2, r3])
v = -w.cross(r)
R = rodrigues(w, c, s)
p = (sp.eye(3) - R) * w.cross(v) + w * (w.dot(v)) * th
moved = R * r + p
gens = (w1, w2, w3, r1, r2, r3, c, s, th, lam)
unit = [w1**2 + w2**2 + w3**2 - 1]
check("exp(xi^ theta) r = r", zero_modulo(moved - r, unit, gens))
# A deliberately wrong twist must fail: v = +w x r.
wrong_p = (sp.eye(3) - R) * w.cross(-v) + w * (w.dot(-v)) * th
check("control: (w x r, w) moves r", not zero_modulo(R * r + wrong_p - r, unit, gens))
# Every point of the axis, r + lambda w, is fixed too.
q = r + lam * w
check("exp(xi^ theta) (r + lambda w) = r + lambda w", zero_modulo(R * q + p - q, unit, gens))
finish()
