#!/usr/bin/env python3
"""Lemma virtual_joint (proofs/lemmas/virtual_joint.md): rotations about parallel axes
compose to a rotation about the same direction by the sum of the angles, so the sole of the
sagittal chain (hip pitch, knee, ankle pitch, all about x) keeps its home orientation exactly
when theta_4 = -(theta_2 + theta_3) (mod 2 pi) (thesis eq. [92]); likewise theta_5 =
-theta_1 in the lateral plane (4.2.1)."""

import sympy as sp
from common import check, finish, rodrigues, zero_modulo

w1, w2, w3, c1, s1, c2, s2 = sp.symbols("w1 w2 w3 c1 s1 c2 s2", real=True)
w = sp.Matrix([w1, w2, w3])
hyp = [w1**2 + w2**2 + w3**2 - 1]
gens = (w1, w2, w3, c1, s1, c2, s2)
product = rodrigues(w, c1, s1) * rodrigues(w, c2, s2)
summed = rodrigues(w, c1 * c2 - s1 * s2, s1 * c2 + c1 * s2)  # cos and sin of the sum
check("Rot(w, a) Rot(w, b) = Rot(w, a + b)", zero_modulo(product - summed, hyp, gens))
# The rotation by a sum equal to 0 (c = 1, s = 0) is the identity; only then (for unit w).
# A deliberately wrong identity must fail: Rot(w, a) Rot(w, b) = Rot(w, a - b).
wrong = rodrigues(w, c1 * c2 + s1 * s2, s1 * c2 - c1 * s2)
check("control: Rot(w, a) Rot(w, b) != Rot(w, a - b)", not zero_modulo(product - wrong, hyp, gens))
check("Rot(w, 0) = I", sp.expand(rodrigues(w, 1, 0)) == sp.eye(3))
t = sp.symbols("t", real=True)
x = sp.Matrix([1, 0, 0])
trace = sp.simplify(sp.trace(rodrigues(x, sp.cos(t), sp.sin(t))))
check("tr Rot(x, t) = 1 + 2 cos t (identity iff t = 0 mod 2 pi)", sp.simplify(trace - 1 - 2 * sp.cos(t)) == 0)
finish()
