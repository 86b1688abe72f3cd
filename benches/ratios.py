#!/usr/bin/env python3
"""Prints a Markdown table of the criterion medians of one run, each group's entries as a
ratio to the group's reference entry (the first name containing REFERENCE, default
"nalgebra-"). Usage: python3 benches/ratios.py [REFERENCE]  (after `cargo bench`)."""

import json
import pathlib
import sys

reference = sys.argv[1] if len(sys.argv) > 1 else "nalgebra-"
root = pathlib.Path("target/criterion")
print("| group | implementation | median (ns) | ratio to reference |")
print("|---|---|---:|---:|")
for group in sorted(p for p in root.iterdir() if p.is_dir() and p.name != "report"):
    medians = {}
    for entry in sorted(group.iterdir()):
        est = entry / "new" / "estimates.json"
        if est.exists():
            medians[entry.name] = json.loads(est.read_text())["median"]["point_estimate"]
    refs = [n for n in medians if reference in n]
    base = medians[refs[0]] if refs else None
    for name, m in medians.items():
        ratio = f"{m / base:.2f}" if base else "-"
        print(f"| {group.name} | {name}{' (reference)' if refs and name == refs[0] else ''} | {m:.1f} | {ratio} |")
