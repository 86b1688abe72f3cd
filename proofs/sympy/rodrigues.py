#!/usr/bin/env python3
"""Lemma rodrigues (proofs/lemmas/rodrigues.md): Rodrigues' formula [9] and the twist
exponential [7] solve the defining differential equation, so they are the exponentials.

With K = [w]x, |w| = 1, c = cos(theta), s = sin(theta) (so dc = -s, ds = c, c^2 + s^2 = 1):
1. K^3 = -|w|^2 K (any w).
2. R = I + s K + (1 - c) K^2 satisfies dR/dtheta = K R, R(0) = I, and R^T R = I.
3. g = [R, (I - R)(w x v) + w w^T v theta] satisfies dg/dtheta = xi^ g, g(0) = I: its
   translation p has dp/dtheta = K p + v.
A linear ODE with an initial value has one solution, exp(xi^ theta)."""

import sympy as sp
from common import check, finish, rodrigues, skew, zero_modulo

w1, w2, w3, v1, v2, v3, c, s, th = sp.symbols("w1 w2 w3 v1 v2 v3 c s theta", real=True)
w = sp.Matrix([w1, w2, w3])
v = sp.Matrix([v1, v2, v3])
unit = [w1**2 + w2**2 + w3**2 - 1]
circle = [c**2 + s**2 - 1]
gens = (w1, w2, w3, c, s)
K = skew(w)

check("K^3 = -|w|^2 K", sp.expand(K**3 + (w.dot(w)) * K) == sp.zeros(3))

R = rodrigues(w, c, s)
dR = c * K + s * K * K  # d/dtheta of R with dc = -s, ds = c
check("Rodrigues: dR/dtheta = K R (|w| = 1)", zero_modulo(dR - K * R, unit, gens))
# A deliberately wrong formula must fail: the sign of the K^2 term flipped.
wrong = sp.eye(3) + s * K - (1 - c) * K * K
check("control: I + s K - (1 - c) K^2 is not a solution",
      not zero_modulo((c * K - s * K * K) - K * wrong, unit, gens))
check("Rodrigues: R(0) = I", sp.expand(rodrigues(w, 1, 0)) == sp.eye(3))
check("Rodrigues: R^T R = I (|w| = 1, c^2 + s^2 = 1)",
      zero_modulo(R.T * R - sp.eye(3), unit + circle, gens))

p = (sp.eye(3) - R) * w.cross(v) + w * (w.dot(v)) * th
dp = -dR * w.cross(v) + w * w.dot(v)
gens2 = (w1, w2, w3, v1, v2, v3, c, s, th)
check("twist exponential [7]: dp/dtheta = K p + v (|w| = 1)",
      zero_modulo(dp - (K * p + v), unit, gens2))
check("twist exponential [7]: p(0) = 0",
      sp.expand(p.subs({c: 1, s: 0, th: 0})) == sp.zeros(3, 1))
finish()
