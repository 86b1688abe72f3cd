#!/usr/bin/env python3
"""SMT proofs (Z3, nonlinear real arithmetic) of the polynomial lemmas, over all reals: each
claim is negated and Z3 answers `unsat` (no counterexample exists). A deliberately wrong claim
is checked to be `sat` (Z3 finds its counterexample), so that the harness itself can fail.

1. cayley (proofs/lemmas/cayley.md): for every a in R^3, the Cayley rotation
   R = ((1 - |a|^2) I + 2 a a^T + 2 [a]x) / (1 + |a|^2) is orthogonal with determinant 1
   (the numerator N satisfies N^T N = (1 + |a|^2)^2 I and det N = (1 + |a|^2)^3).
2. pk2 (proofs/lemmas/pk2.md): the intermediate point z = alpha w1 + beta w2 + gamma (w1 x w2)
   of PK2 with alpha = (t b - c) / (t^2 - 1), beta = (t c - b) / (t^2 - 1), t = w1.w2,
   b = w2.u, c = w1.v satisfies w1.z = w1.v and w2.z = w2.u (for unit w1, w2 with t^2 != 1),
   whatever gamma: it lies on both circles' planes.
3. pk1 (proofs/lemmas/pk1.md): C^2 + S^2 = |u|^2 |v|^2 for unit w and u, v normal to w, with
   C = u.v, S = w.(u x v): the PK1 angle atan2(S, C) is defined whenever u, v != 0.

Usage: python3 proofs/z3/polynomial_lemmas.py (needs z3-solver; exits non-zero on a failure)."""

import sys

import z3

failures = []


def prove(name, hypotheses, claim, expect_proved=True, timeout_ms=120_000):
    s = z3.Solver()
    s.set("timeout", timeout_ms)
    s.add(*hypotheses)
    s.add(z3.Not(claim))
    r = s.check()
    proved = r == z3.unsat
    ok = proved if expect_proved else r == z3.sat
    tag = "ok   " if ok else "FAIL "
    print(f"{tag}{name}: {r}")
    if not ok:
        failures.append(name)


def vec(name):
    return [z3.Real(f"{name}{i}") for i in range(3)]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def det(m):
    return dot(m[0], cross(m[1], m[2]))


# 1. Cayley rotations.
a = vec("a")
n2 = dot(a, a)
skew = [[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]]
N = [[(1 - n2) * (1 if i == j else 0) + 2 * a[i] * a[j] + 2 * skew[i][j] for j in range(3)] for i in range(3)]
NtN = matmul(transpose(N), N)
scale = (1 + n2) ** 2
prove("cayley: N^T N = (1 + |a|^2)^2 I", [],
      z3.And(*[NtN[i][j] == (scale if i == j else 0) for i in range(3) for j in range(3)]))
prove("cayley: det N = (1 + |a|^2)^3", [], det(N) == (1 + n2) ** 3)
# Control: with the skew term's sign flipped in one entry only, N is not orthogonal.
Nbad = [row[:] for row in N]
Nbad[0][1] = (1 - n2) * 0 + 2 * a[0] * a[1] - 2 * skew[0][1]
NtNbad = matmul(transpose(Nbad), Nbad)
prove("control: a broken Cayley numerator is not orthogonal", [],
      z3.And(*[NtNbad[i][j] == (scale if i == j else 0) for i in range(3) for j in range(3)]),
      expect_proved=False)

# 2. PK2's intermediate point.
t, b, c, g = z3.Reals("t b c gamma")
w1, w2 = vec("w"), vec("x")
alpha = (t * b - c) / (t * t - 1)
beta = (t * c - b) / (t * t - 1)
z = [alpha * w1[i] + beta * w2[i] + g * cross(w1, w2)[i] for i in range(3)]
hyp = [dot(w1, w1) == 1, dot(w2, w2) == 1, dot(w1, w2) == t, t * t != 1]
prove("pk2: w1 . z = c", hyp, dot(w1, z) == c)
prove("pk2: w2 . z = b", hyp, dot(w2, z) == b)
prove("control: w1 . z = b is false", hyp, dot(w1, z) == b, expect_proved=False)

# 3. PK1's rotation of u into v's direction.
w, u, v = vec("n"), vec("u"), vec("v")
C = dot(u, v)
S = dot(w, cross(u, v))
hyp = [dot(w, w) == 1, dot(w, u) == 0, dot(w, v) == 0]
# (The vector identity C u + S (w x u) = |u|^2 v is beyond Z3's nonlinear solver within two
# minutes; proofs/sympy/pk1.py proves it by a Groebner basis reduction.)
prove("pk1: C^2 + S^2 = |u|^2 |v|^2", hyp, C * C + S * S == dot(u, u) * dot(v, v))

if failures:
    print(f"{len(failures)} failed: {failures}")
    sys.exit(1)
