"""Shared pieces of the sympy proofs: skew matrices, the Rodrigues form given (c, s), and a
check that a polynomial expression is zero modulo the ideal of its hypotheses (a Groebner
basis reduction: lhs - rhs reduces to 0, so the identity holds wherever the hypotheses do)."""

import sys

import sympy as sp

failures = []


def skew(w):
    return sp.Matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def rodrigues(w, c, s):
    """I + s [w]x + (1 - c) [w]x^2: the rotation by the angle with cosine c and sine s."""
    k = skew(w)
    return sp.eye(3) + s * k + (1 - c) * k * k


def zero_modulo(expr, hypotheses, gens):
    """Whether every entry of expr reduces to 0 modulo the ideal of the hypotheses."""
    entries = list(expr) if isinstance(expr, sp.MatrixBase) else [expr]
    basis = sp.groebner(hypotheses, *gens, order="grevlex") if hypotheses else None
    for e in entries:
        e = sp.expand(e)
        if e == 0:
            continue
        if basis is None:
            return False
        _, r = sp.reduced(e, list(basis), *gens, order="grevlex")
        if sp.expand(r) != 0:
            return False
    return True


def check(name, ok):
    print(("ok   " if ok else "FAIL ") + name)
    if not ok:
        failures.append(name)


def finish():
    if failures:
        print(f"{len(failures)} failed: {failures}")
        sys.exit(1)
