#!/usr/bin/env python3
"""Checks that paper/paper.pdf holds the numbers of experiments/out as they stand: the
reproduction's counts (rows, reproduced, explained, not explained) and the comparison's
success rates, by the PDF's text (pdftotext, Debian poppler-utils). Run by CI after
bash paper/build.sh."""

import csv
import pathlib
import re
import subprocess
import sys

root = pathlib.Path(__file__).resolve().parents[1]
out = root / "experiments/out"
text = subprocess.run(["pdftotext", "-layout", str(root / "paper/paper.pdf"), "-"],
                      capture_output=True, text=True, check=True).stdout
flat = re.sub(r"\s+", " ", text)
rows = list(csv.DictReader(open(out / "thesis_tables.csv")))
comparison = list(csv.DictReader(open(out / "ik_comparison.csv")))
count = {v: sum(r["verdict"] == v for r in rows) for v in ["reproduced", "explained", "not explained"]}
expected = [
    f"Of the {len(rows)} numbers the thesis computes and prints",
    f"{count['reproduced']} reproduce to every printed digit",
    f"{count['explained']} are explained",
    f"{count['not explained']} are not explained",
]
for r in comparison:
    expected.append(f"{r['method']} {round(float(r['success_rate_reachable']) * 100, 1)} %")
failures = [e for e in expected if e not in flat]
for e in expected:
    print(("ok   " if e not in failures else "FAIL ") + e)
if failures:
    sys.exit(f"{len(failures)} numbers of experiments/out are not in the paper")
