#!/usr/bin/env python3
"""Lemma pk1 (proofs/lemmas/pk1.md): Paden-Kahan subproblem 1 [10, 11].

With a unit axis w, u' and v' the projections of p - r and k - r on the plane normal to w,
C = u'.v' and S = w.(u' x v'):
1. C u' + S (w x u') = |u'|^2 v'   (u'.w = v'.w = 0, |w| = 1): the rotation by
   theta* = atan2(S, C) turns u' into the direction of v' (cos = C / n, sin = S / n with
   n = |u'| |v'|, and n^2 = C^2 + S^2).
2. C^2 + S^2 = |u'|^2 |v'|^2 (same hypotheses): so theta* is defined whenever u', v' != 0.
3. The squared distance |R(theta) u' - v'|^2 = |u'|^2 + |v'|^2 - 2 (C cos + S sin): the
   distance from the rotated point to k is least at theta*, and it is zero (exact) exactly
   when |u'| = |v'| and the axial components agree; otherwise the answer is least squares.
   The point reached, R(theta*) u' = |u'| v' / |v'|, is the point of p's circle in the
   direction of v' from the circle's centre: the thesis's "closest point in the direction
   of k" (4.1.2), exactly."""

import sympy as sp
from common import check, finish, rodrigues, skew, zero_modulo

w1, w2, w3, u1, u2, u3, x1, x2, x3, c, s = sp.symbols("w1 w2 w3 u1 u2 u3 x1 x2 x3 c s", real=True)
w = sp.Matrix([w1, w2, w3])
u = sp.Matrix([u1, u2, u3])
v = sp.Matrix([x1, x2, x3])
C = u.dot(v)
S = w.dot(u.cross(v))
hyp = [w1**2 + w2**2 + w3**2 - 1, w.dot(u), w.dot(v)]
gens = (w1, w2, w3, u1, u2, u3, x1, x2, x3, c, s)
check("C u' + S (w x u') = |u'|^2 v'", zero_modulo(C * u + S * w.cross(u) - u.dot(u) * v, hyp, gens))
check("C^2 + S^2 = |u'|^2 |v'|^2", zero_modulo(C**2 + S**2 - u.dot(u) * v.dot(v), hyp, gens))
R = rodrigues(w, c, s)
d = R * u - v
check("|R u' - v'|^2 = |u'|^2 + |v'|^2 - 2 (C c + S s)",
      zero_modulo(d.dot(d) - (u.dot(u) + v.dot(v) - 2 * (C * c + S * s)), hyp + [c**2 + s**2 - 1], gens))
# A deliberately wrong identity must fail: the sign of S flipped.
check("control: C u' - S (w x u') != |u'|^2 v'",
      not zero_modulo(C * u - S * w.cross(u) - u.dot(u) * v, hyp, gens))
# R(theta) u' = c u' + s (w x u') on the plane: so R(theta*) u' n = C u' + S (w x u').
check("R u' = c u' + s (w x u') for u' normal to w",
      zero_modulo(R * u - (c * u + s * w.cross(u)), hyp, gens))
finish()
