#!/usr/bin/env python3
"""Symbolic checks (sympy) of the coefficient functions in src/lie/coefficients.rs.

1. The Taylor coefficients that the Rust code uses: the factorial series
   sum_k (-1)^k theta^(2k) / (2k+n)! for sin(t)/t (n=1), (1-cos t)/t^2 (n=2),
   (t - sin t)/t^3 (n=3), and minus it for (1 - t^2/2 - cos t)/t^4 (n=4) and
   (t - sin t - t^3/6)/t^5 (n=5); and the table INVERSE_JACOBIAN_SERIES, read from the Rust
   source, against the series of 1/t^2 - (1 + cos t)/(2 t sin t); and the table
   ASIN_OVER_X_SERIES of src/lie/coefficients.rs against the series of asin(s)/s.
2. 1/t^2 - (1 + cos t)/(2 t sin t) == 1/t^2 - cot(t/2)/(2t) (the form evaluated at pi).
3. The last coefficient of Q in Solà (eq. 180), -(c4 - 3 c5)/2, equals Barfoot & Furgale's
   (2t - 3 sin t + t cos t)/(2 t^5).
4. The exponential's three coefficients below EXP_SERIES_THRESHOLD (pi/2, read from the Rust
   source), as the Rust code evaluates them: the first EXP_TERMS terms of the factorial
   series, each coefficient 1/(2k+n)! (the factorial rounded to a double, then the quotient),
   by the expressions of `exp_series` and `estrin_powers` read from the Rust source and
   evaluated here in f64 (Python floats are IEEE doubles, and neither program fuses a
   multiply and an add). The first omitted term at the threshold is below 1.3e-18 of the
   value, and at 20,000 seeded random angles of [0, pi/2) and at the threshold's edges the
   error against 50-digit values is below 2 eps. The same evaluation at 68 angles is
   committed bit for bit in proofs/reference/exp_series_bits.txt, which
   tests/coefficients.rs compares with the Rust results: so the evaluation checked here is
   the one the library performs. `--write` rewrites that file; without it, a file that
   differs from this evaluation fails.

Usage: python3 proofs/series_coefficients.py   (needs sympy; exits non-zero on a mismatch)
"""

import pathlib
import re
import sys

import sympy as sp

t = sp.symbols("t", positive=True)
ROOT = pathlib.Path(__file__).resolve().parent.parent
failures = []


def check(name, ok):
    print(("ok   " if ok else "FAIL ") + name)
    if not ok:
        failures.append(name)


closed = {
    1: sp.sin(t) / t,
    2: (1 - sp.cos(t)) / t**2,
    3: (t - sp.sin(t)) / t**3,
    4: (1 - t**2 / 2 - sp.cos(t)) / t**4,
    5: (t - sp.sin(t) - t**3 / 6) / t**5,
}
sign = {1: 1, 2: 1, 3: 1, 4: -1, 5: -1}
for n, f in closed.items():
    series = sp.series(f, t, 0, 24).removeO()
    expected = sum(sign[n] * (-1) ** k * t ** (2 * k) / sp.factorial(2 * k + n) for k in range(12))
    check(f"factorial series n={n}", sp.simplify(series - expected) == 0)

jinv = 1 / t**2 - (1 + sp.cos(t)) / (2 * t * sp.sin(t))
source = (ROOT / "src/lie/coefficients.rs").read_text()
table = re.search(r"INVERSE_JACOBIAN_SERIES: \[f64; 10\] = \[(.*?)\];", source, re.S).group(1)
fractions = [sp.Rational(a) / sp.Rational(b) for a, b in re.findall(r"([\d.]+)\s*/\s*([\d.]+)", table)]
series = sp.Poly(sp.series(jinv, t, 0, 20).removeO(), t)
coeffs = [series.coeff_monomial(t ** (2 * k)) for k in range(10)]
check("INVERSE_JACOBIAN_SERIES has 10 entries", len(fractions) == 10)
check("INVERSE_JACOBIAN_SERIES equals the Taylor series", fractions == coeffs)
# Control: the table with one coefficient changed (1/700 for the second) is not the series.
wrong = list(fractions)
wrong[1] = sp.Rational(1, 700)
check("control: a table with a wrong coefficient is not the Taylor series", wrong != coeffs)
check("control: sin(t)/t's series is not 1 - t^2/3! + t^4/4!",
      sp.simplify(sp.series(closed[1], t, 0, 6).removeO() - (1 - t**2 / 6 + t**4 / 24)) != 0)

so3_source = source  # ASIN_OVER_X_SERIES lives in src/lie/coefficients.rs too
table = re.search(r"ASIN_OVER_X_SERIES: \[f64; 9\] = \[(.*?)\];", so3_source, re.S).group(1)
asin_table = [sp.Rational(a) / sp.Rational(b) for a, b in re.findall(r"([\d.]+)\s*/\s*([\d.]+)", table)]
x = sp.symbols("x", positive=True)
asin_series = sp.Poly(sp.series(sp.asin(x) / x, x, 0, 18).removeO(), x)
asin_coeffs = [asin_series.coeff_monomial(x ** (2 * k)) for k in range(9)]
check("ASIN_OVER_X_SERIES has 9 entries", len(asin_table) == 9)
check("ASIN_OVER_X_SERIES equals the Taylor series of asin(s)/s", asin_table == asin_coeffs)
# The first omitted term at the series' bound s^2 = 0.01 is below 1e-20.
first_omitted = sp.Poly(sp.series(sp.asin(x) / x, x, 0, 20).removeO(), x).coeff_monomial(x**18)
check("asin(s)/s: the first omitted term at s^2 = 0.01 is below 1e-20",
      first_omitted * sp.Rational(1, 100) ** 9 < sp.Rational(1, 10**20))

cot_form = 1 / t**2 - sp.cot(t / 2) / (2 * t)
check("(1 + cos)/(2 t sin) = cot(t/2)/(2t)", sp.simplify((jinv - cot_form).rewrite(sp.tan)) == 0)

barfoot = (2 * t - 3 * sp.sin(t) + t * sp.cos(t)) / (2 * t**5)
sola = -(closed[4] - 3 * closed[5]) / 2
check("Solà's last Q coefficient equals Barfoot's", sp.simplify(barfoot - sola) == 0)

# 4. The exponential's series below EXP_SERIES_THRESHOLD, evaluated as in f64.
import math
import random
import struct

import mpmath

mpmath.mp.dps = 50
check("EXP_SERIES_THRESHOLD is a quarter turn",
      "pub const EXP_SERIES_THRESHOLD: f64 = core::f64::consts::FRAC_PI_2;" in source)
exp_terms = int(re.search(r"const EXP_TERMS: usize = (\d+);", source).group(1))
# The coefficients as the Rust const fns compute them: these lines, verbatim.
check("the Rust coefficients are (-1)^k / (2k + n)!, as computed here",
      "let magnitude = inverse_factorial(2 * k as u32 + n);" in source
      and "c[k] = if k % 2 == 0 { magnitude } else { -magnitude };" in source
      and "1.0 / (factorial as f64)" in source
      and "exp_series_coefficients(1),\n    exp_series_coefficients(2),\n    exp_series_coefficients(3)," in source)


def series_coefficients(n):
    return [(1.0 if k % 2 == 0 else -1.0) / float(sp.factorial(2 * k + n)) for k in range(exp_terms)]


# The evaluation: the bodies of `estrin_powers` and `exp_series`, read from the Rust source and
# evaluated as Python expressions (the same operations in the same order).
powers_body = re.search(r"fn estrin_powers<T: Real>\(theta_sq: T\) -> \[T; 4\] \{\n(.*?)\n\}", source, re.S).group(1)
series_body = re.search(r"fn exp_series<T: Real>\(c: &\[f64; EXP_TERMS\], \[x, x2, x4, x8\]: \[T; 4\]\) -> T \{\n(.*?)\n\}", source, re.S).group(1)


def rust_lines(body):
    """(name, expression) of each `let name = expression;`, and the final expression."""
    lets = re.findall(r"let (\w+) = (.*?);", body)
    last = body.strip().splitlines()[-1].strip()
    return lets, last


def estrin(c, theta_sq):
    lets, last = rust_lines(powers_body)
    env = {"theta_sq": theta_sq}
    for name, expr in lets:
        env[name] = eval(expr, {}, env)
    x, x2, x4, x8 = eval(last, {}, env)
    lets, last = rust_lines(series_body)
    env = {"x": x, "x2": x2, "x4": x4, "x8": x8, "l": lambda i: c[i]}
    for name, expr in lets:
        if name == "l":
            continue
        env[name] = eval(expr, {}, env)
    return eval(last, {}, env)


check("the Rust evaluation was read (powers: x2, x4; series: low, middle, high)",
      [n for n, _ in rust_lines(powers_body)[0]] == ["x2", "x4"]
      and [n for n, _ in rust_lines(series_body)[0] if n != "l"] == ["low", "middle", "high"])


def reference(n, x):
    if x == 0:
        return mpmath.mpf(1) / mpmath.factorial(n)
    u = mpmath.sqrt(mpmath.mpf(x))
    return {1: mpmath.sin(u) / u, 2: (1 - mpmath.cos(u)) / u**2, 3: (u - mpmath.sin(u)) / u**3}[n]


edge = (math.pi / 2) ** 2
for n in (1, 2, 3):
    omitted = mpmath.mpf(edge) ** exp_terms / mpmath.factorial(2 * exp_terms + n)
    check(f"exp series n={n}: the first omitted term at pi/2 is below 1.3e-18 of the value",
          omitted / reference(n, edge) < mpmath.mpf("1.3e-18"))
rng = random.Random(20261222)
angles = [rng.uniform(0.0, math.pi / 2) for _ in range(20000)]
angles += [0.0, 1e-8, 0.5, math.pi / 2 - 1e-12, math.nextafter(math.pi / 2, 0.0)]
coefficients = {n: series_coefficients(n) for n in (1, 2, 3)}
for n in (1, 2, 3):
    worst = max(
        abs((mpmath.mpf(estrin(coefficients[n], a * a)) - reference(n, a * a)) / reference(n, a * a))
        for a in angles
        if a * a < edge
    ) / mpmath.mpf(2) ** -52
    print(f"     exp series n={n}: largest error {float(worst):.3f} eps")
    check(f"exp series n={n}: within 2 eps of 50-digit values on [0, pi/2)", worst < 2)
# Control: two terms fewer (to x^8) are not within 2 eps near the threshold.
short = coefficients[1][:-2] + [0.0, 0.0]
a = math.nextafter(math.pi / 2, 0.0)
check("control: nine terms of sin(t)/t miss 2 eps at pi/2",
      abs((estrin(short, a * a) - reference(1, a * a)) / reference(1, a * a)) > 2 * 2.0**-52)

# The bits: theta^2 and the three coefficients as hexadecimal f64 bit patterns.
def bits(v):
    return struct.unpack("<Q", struct.pack("<d", v))[0]


bits_path = ROOT / "proofs/reference/exp_series_bits.txt"
rows = ["# theta^2 sin(t)/t (1-cos t)/t^2 (t-sin t)/t^3: f64 bit patterns (hex), written by"
        " proofs/series_coefficients.py --write; read by tests/coefficients.rs"]
for a in angles[:64] + angles[-4:]:
    x = a * a
    rows.append(" ".join(f"{bits(v):016x}" for v in [x] + [estrin(coefficients[n], x) for n in (1, 2, 3)]))
text = "\n".join(rows) + "\n"
if "--write" in sys.argv:
    bits_path.write_text(text)
check("proofs/reference/exp_series_bits.txt holds this evaluation (68 angles)",
      bits_path.exists() and bits_path.read_text() == text)

sys.exit(1 if failures else 0)
