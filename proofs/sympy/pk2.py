#!/usr/bin/env python3
"""Lemma pk2 (proofs/lemmas/pk2.md), part 2: PK2's angles from four dot products.

With unit axes w1, w2, n = w1 x w2, a = w1 . w2, any point c = alpha w1 + beta w2 + g n, the
projections u2' = u - w2 (w2 . u), c2' = c - w2 (w2 . c) on the plane normal to w2, and
c1' = c - w1 (w1 . c), v1' = v - w1 (w1 . v) on the plane normal to w1, PK1's atan2
arguments for theta2 (u -> c about w2) and theta1 (c -> v about w1) are

    w2 . (u2' x c2') = alpha y2 - g x2,   u2' . c2' = alpha x2 + g y2,
    w1 . (c1' x v1') = beta y1 - g x1,    c1' . v1' = beta x1 + g y1,

with x2 = w1 . u - a (w2 . u), y2 = n . u, x1 = w2 . v - a (w1 . v), y1 = n . v: for every
alpha, beta, g (src/subproblems.rs, pk2)."""

import sympy as sp
from common import check, finish, zero_modulo

a1, a2, a3, b1, b2, b3, u1, u2, u3, v1, v2, v3, al, be, g = sp.symbols(
    "a1 a2 a3 b1 b2 b3 u1 u2 u3 v1 v2 v3 alpha beta g", real=True)
w1 = sp.Matrix([a1, a2, a3])
w2 = sp.Matrix([b1, b2, b3])
u = sp.Matrix([u1, u2, u3])
v = sp.Matrix([v1, v2, v3])
gens = (a1, a2, a3, b1, b2, b3, u1, u2, u3, v1, v2, v3, al, be, g)
hyp = [w1.dot(w1) - 1, w2.dot(w2) - 1]
n = w1.cross(w2)
a = w1.dot(w2)
c = al * w1 + be * w2 + g * n
up2, cp2 = u - w2 * w2.dot(u), c - w2 * w2.dot(c)
cp1, vp1 = c - w1 * w1.dot(c), v - w1 * w1.dot(v)
x2, y2 = w1.dot(u) - a * w2.dot(u), n.dot(u)
x1, y1 = w2.dot(v) - a * w1.dot(v), n.dot(v)
check("w2 . (u2' x c2') = alpha y2 - g x2", zero_modulo(w2.dot(up2.cross(cp2)) - (al * y2 - g * x2), hyp, gens))
check("u2' . c2' = alpha x2 + g y2", zero_modulo(up2.dot(cp2) - (al * x2 + g * y2), hyp, gens))
check("w1 . (c1' x v1') = beta y1 - g x1", zero_modulo(w1.dot(cp1.cross(vp1)) - (be * y1 - g * x1), hyp, gens))
check("c1' . v1' = beta x1 + g y1", zero_modulo(cp1.dot(vp1) - (be * x1 + g * y1), hyp, gens))
# Deliberately wrong: the sign of g's term in theta2's sine flipped, and the unit hypothesis
# dropped (the identities need unit axes).
check("control: w2 . (u2' x c2') != alpha y2 + g x2",
      not zero_modulo(w2.dot(up2.cross(cp2)) - (al * y2 + g * x2), hyp, gens))
check("control: not without |w2| = 1",
      not zero_modulo(up2.dot(cp2) - (al * x2 + g * y2), [w1.dot(w1) - 1], gens))
finish()
