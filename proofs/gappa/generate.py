#!/usr/bin/env python3
"""Writes and runs the Gappa proofs of the series branches of src/lie/coefficients.rs, from the
Rust constants themselves (SERIES_THRESHOLD, TERMS, INVERSE_JACOBIAN_SERIES are read from the
source, so that the proofs cannot drift from the code).

For each series, over every double theta^2 in [0, SERIES_THRESHOLD^2]:
- the factorial series sum_k (-1)^k t^k / (2k+n)! (n = 4, 5: the two Q coefficients; the
  exponential's three, n = 1..3, have been evaluated otherwise since 2026-12-22, below
  EXP_SERIES_THRESHOLD, and are checked numerically by proofs/series_coefficients.py, not
  here: Gappa did not prove that evaluation's bound within ten minutes, without hints),
  evaluated as the Rust code does (the first term
  1/n! by successive divisions, each next term -term * t / ((m+1)(m+2)) rounded at each
  operation, summed from the smallest term up, in IEEE binary64 round-to-nearest), is within
  the printed bound of the exact truncated series (exact coefficients 1/(2k+n)!);
- the inverse-Jacobian series, evaluated by Horner's rule on the Rust table (each coefficient
  rounded to binary64 as the compiler does), is within the bound of the exact truncated series
  with the exact coefficients (-1)^k B_{2k+2} / (2k+2)! (Bernoulli numbers, computed here with
  exact fractions, independently of the Rust table).
The truncation remainder is added by hand: each series alternates with terms decreasing in
magnitude for t <= 0.25 (the factorial series) or is bounded by a geometric tail (the
inverse-Jacobian series, radius (2 pi)^2), so the remainder is at most the first omitted term's
bound, printed beside; the sum bounds the distance to the true function.

Usage: python3 proofs/gappa/generate.py   (needs gappa on PATH; exits non-zero on a failure)"""

import math
import pathlib
import re
import subprocess
import sys
from fractions import Fraction

ROOT = pathlib.Path(__file__).resolve().parents[2]
OUT = pathlib.Path(__file__).resolve().parent / "generated"
src = (ROOT / "src/lie/coefficients.rs").read_text()
threshold = float(re.search(r"pub const SERIES_THRESHOLD: f64 = ([\d.]+);", src).group(1))
terms = int(re.search(r"const TERMS: usize = (\d+);", src).group(1))
table_src = re.search(r"INVERSE_JACOBIAN_SERIES: \[f64; (\d+)\] = \[(.*?)\];", src, re.S)
table = [Fraction(a) / Fraction(b) for a, b in re.findall(r"([\d.]+)\s*/\s*([\d.]+)", table_src.group(2))]
assert len(table) == int(table_src.group(1))
t2max = Fraction(threshold) ** 2
BOUND_EXP = -52  # the claimed bound: 2^-52 absolute (the coefficients are at most 1)
failures = []


def bernoulli(n):
    """B_n as an exact fraction (Akiyama-Tanigawa)."""
    a = [Fraction(0)] * (n + 1)
    for m in range(n + 1):
        a[m] = Fraction(1, m + 1)
        for j in range(m, 0, -1):
            a[j - 1] = j * (a[j - 1] - a[j])
    return a[0]


def proves(name, text):
    """Whether gappa proves the script's claim."""
    OUT.mkdir(exist_ok=True)
    path = OUT / f"{name}.g"
    path.write_text(text)
    r = subprocess.run(["gappa", str(path)], capture_output=True, text=True)
    return r.returncode == 0 and "Warning" not in r.stderr and "Error" not in r.stderr, r


def run(name, text, remainder):
    ok, r = proves(name, text)
    print(("ok   " if ok else "FAIL ") + f"{name}: |computed - exact truncated| <= 2^{BOUND_EXP}"
          f" for theta^2 in [0, {float(t2max)}]; truncation remainder <= {remainder:.1e}")
    if not ok:
        print(r.stdout, r.stderr)
        failures.append(name)


def factorial_series(n):
    lines = ["@rnd = float<ieee_64, ne>;", "t2 = rnd(T2);"]
    # first = 1/n! by successive divisions, rounded each time (as the Rust loop does).
    first = "1"
    for i in range(2, n + 1):
        name = "x0" if i == n else f"f{i}"
        lines.append(f"{name} rnd= {first} / {i};")
        first = name
    if n == 1:
        lines.append("x0 = 1;")
    lines.append(f"X0 = 1 / {math.factorial(n)};")
    for k in range(1, terms):
        m = 2 * (k - 1) + n
        d = (m + 1) * (m + 2)
        lines.append(f"x{k} rnd= -(x{k - 1} * t2) / {d};")
        lines.append(f"X{k} = -(X{k - 1} * t2) / {d};")
    # Summed from the smallest term up.
    acc, exact = f"x{terms - 1}", f"X{terms - 1}"
    for k in range(terms - 2, -1, -1):
        lines.append(f"s{k} rnd= {acc} + x{k};")
        lines.append(f"S{k} = {exact} + X{k};")
        acc, exact = f"s{k}", f"S{k}"
    lines.append(f"{{ T2 in [0, {float(t2max)!r}] -> |{acc} - {exact}| <= 1b{BOUND_EXP} }}")
    remainder = float(t2max) ** terms / math.factorial(2 * terms + n)
    return "\n".join(lines) + "\n", remainder


for n in (4, 5):
    text, rem = factorial_series(n)
    run(f"factorial_series_{n}", text, rem)

# The inverse-Jacobian series: Horner on the Rust table against the exact coefficients.
exact = [(-1) ** k * bernoulli(2 * k + 2) / math.factorial(2 * k + 2) for k in range(len(table))]
# (-1)^k B_{2k+2} / (2k+2)! is positive for every k: B_{2k+2} alternates in sign from B_2 > 0.
lines = ["@rnd = float<ieee_64, ne>;", "t2 = rnd(T2);"]
for k, c in enumerate(table):
    lines.append(f"c{k} = rnd({c.numerator} / {c.denominator});")
acc, ex = "0", "0"
for k in range(len(table) - 1, -1, -1):
    e = exact[k]
    lines.append(f"h{k} rnd= {acc} * t2 + c{k};")
    lines.append(f"H{k} = {ex} * t2 + {e.numerator} / {e.denominator};")
    acc, ex = f"h{k}", f"H{k}"
lines.append(f"{{ T2 in [0, {float(t2max)!r}] -> |{acc} - {ex}| <= 1b{BOUND_EXP} }}")
# Tail: the coefficients decrease by about (2 pi)^-2 per term; bound the rest geometrically.
nxt = abs((-1) ** len(table) * bernoulli(2 * len(table) + 2) / math.factorial(2 * len(table) + 2))
ratio = float(t2max) / (2 * math.pi) ** 2
run("inverse_jacobian_series", "\n".join(lines) + "\n",
    float(nxt) * float(t2max) ** len(table) / (1 - ratio))

# Controls: a wrong claim must not be proved. A coefficient off by one part in 10^6 (a wrong
# series), and a bound of 2^-80, far below the rounding of the first term, both fail.
text, _ = factorial_series(1)
wrong = text.replace("X0 = 1 / 1;", "X0 = 1.000001;")
ok, _ = proves("control_wrong_coefficient", wrong)
print(("ok   " if not ok else "FAIL ") + "control: a series with a wrong coefficient is not proved")
if ok:
    failures.append("control_wrong_coefficient")
ok, _ = proves("control_too_tight", factorial_series(2)[0].replace(f"1b{BOUND_EXP}", "1b-80"))
print(("ok   " if not ok else "FAIL ") + "control: a bound of 2^-80 is not proved")
if ok:
    failures.append("control_too_tight")

if failures:
    print(f"{len(failures)} failed: {failures}")
    sys.exit(1)
