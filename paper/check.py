#!/usr/bin/env python3
"""Checks that paper/paper.pdf holds the numbers of experiments/out as they stand, and that
they are read, not retyped. Needs pdftotext (Debian poppler-utils) and typst (the command line or PyPI's). Run by CI after
`bash paper/build.sh`.

1. The PDF's text holds the reproduction's counts (rows, reproduced, explained, not
   explained) and every method's success rates (on the reachable targets and on those
   reachable within the limits), matched as whole numbers.
2. Perturbation: the paper is rebuilt from a copy of experiments/out with the counts and two
   success rates changed; the new values must appear and the sentences with the old ones must
   not, so that the prose, not only the tables, follows the data."""

import csv
import io
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

root = pathlib.Path(__file__).resolve().parents[1]


def compile_typst(root_dir, source, pdf):
    """Typst's command line when it is installed, else the same compiler from PyPI (as
    build.sh chooses)."""
    if shutil.which("typst"):
        subprocess.run(["typst", "compile", "--root", str(root_dir), str(source), str(pdf)], check=True)
    else:
        import typst
        typst.compile(str(source), output=str(pdf), root=str(root_dir))


def text_of(pdf):
    t = subprocess.run(["pdftotext", "-layout", str(pdf), "-"], capture_output=True,
                       text=True, check=True).stdout
    return re.sub(r"\s+", " ", t.replace("\u00ad", "").replace("­", ""))


def pct(x):
    return f"{round(float(x) * 100, 1):.1f} %"


def expected(out):
    rows = list(csv.DictReader(open(out / "thesis_tables.csv")))
    comparison = list(csv.DictReader(open(out / "ik_comparison.csv")))
    if not rows or not comparison:
        sys.exit("experiments/out has no reproduction or no comparison rows")
    n = {v: sum(r["verdict"] == v for r in rows) for v in ["reproduced", "explained", "not explained"]}
    phrases = [
        f"Of the {len(rows)} numbers the thesis computes and prints",
        f"{n['reproduced']} reproduce to every printed digit",
        f"{n['explained']} are explained by a named hypothesis",
        f"{n['not explained']} are not explained",
    ]
    rates = [(r["method"], pct(r["success_rate_reachable"]), pct(r["success_rate_within_limits"]))
             for r in comparison]
    return phrases, rates


def check(pdf, out, label):
    flat = text_of(pdf)
    phrases, rates = expected(out)
    failures = []
    for p in phrases:
        ok = re.search(r"(?<![\d.])" + re.escape(p), flat) is not None
        print(("ok   " if ok else "FAIL ") + f"{label}: {p}")
        failures += [] if ok else [p]
    for method, reach, limits in rates:
        # The comparison's table row: the method, then its two success rates.
        ok = re.search(rf"(?<![\w-]){re.escape(method)} {re.escape(reach)} {re.escape(limits)}", flat) is not None
        print(("ok   " if ok else "FAIL ") + f"{label}: {method} {reach} (reachable), {limits} (within limits)")
        failures += [] if ok else [method]
    return flat, failures


flat, failures = check(root / "paper/paper.pdf", root / "experiments/out", "paper")

# The perturbation: a copy of the paper and its data, with changed numbers.
with tempfile.TemporaryDirectory() as tmp:
    tmp = pathlib.Path(tmp)
    shutil.copytree(root / "paper", tmp / "paper", ignore=shutil.ignore_patterns("*.pdf"))
    out = tmp / "experiments/out"
    shutil.copytree(root / "experiments/out", out, ignore=shutil.ignore_patterns("figures"))
    (out / "figures").symlink_to(root / "experiments/out/figures")
    table = list(csv.DictReader(open(out / "thesis_tables.csv")))
    fields = list(table[0].keys())
    first = next(r for r in table if r["verdict"] == "reproduced")
    first["verdict"] = "not explained"  # one reproduced row less, one unexplained more
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=fields, lineterminator="\n")
    w.writeheader()
    w.writerows(table)
    (out / "thesis_tables.csv").write_text(buf.getvalue())
    comp = list(csv.DictReader(open(out / "ik_comparison.csv")))
    cfields = list(comp[0].keys())
    full = [r for r in comp if r["success_rate_reachable"] == "1.0000"]
    for r in full[:1]:
        r["success_rate_reachable"] = "0.5000"  # a method that reached every target now does not
    comp[0]["success_rate_within_limits"] = "0.1234"
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=cfields, lineterminator="\n")
    w.writeheader()
    w.writerows(comp)
    (out / "ik_comparison.csv").write_text(buf.getvalue())
    pdf = tmp / "paper/paper.pdf"
    compile_typst(tmp, tmp / "paper/paper.typ", pdf)
    perturbed, f2 = check(pdf, out, "perturbed")
    failures += f2
    old, _ = expected(root / "experiments/out")
    for p in old[1:]:
        if p in f"{expected(out)[0]}":
            continue
        ok = re.search(r"(?<![\d.])" + re.escape(p), perturbed) is None
        print(("ok   " if ok else "FAIL ") + f"perturbed: the old '{p}' is gone")
        failures += [] if ok else [p]
    if full:
        m = full[0]["method"]
        # The prose must no longer count the perturbed method among those reaching every target.
        names = {"closed": "the closed form", "newton": "Newton's method", "dls": "damped least squares", "qp": "the Clarabel QP"}
        sentence = re.search(r"and ([^.;]*) reach 100\.0 % of them", perturbed)
        ok = sentence is not None and names.get(m, m) not in sentence.group(1)
        print(("ok   " if ok else "FAIL ") + f"perturbed: the abstract no longer says {m} reaches every target")
        failures += [] if ok else ["abstract"]

if failures:
    sys.exit(f"{len(failures)} checks failed: {failures}")
