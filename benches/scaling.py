#!/usr/bin/env python3
"""After `cargo bench --bench scaling`: the median time of each operation for each chain
length (target/criterion/scaling <what>/n<joints>), the exponent k of a least-squares fit
time ~ c n^k on log-log axes, written to experiments/out/scaling.csv, and a log-log plot
experiments/out/figures/scaling.svg (written by hand: no plotting library needed)."""

import json
import math
import pathlib

root = pathlib.Path("target/criterion")
out = pathlib.Path("experiments/out")
series = {}
for group in sorted(root.glob("scaling *")):
    what = group.name.removeprefix("scaling ")
    for entry in sorted(group.glob("n*")):
        est = entry / "new" / "estimates.json"
        if est.exists():
            n = int(entry.name[1:])
            series.setdefault(what, []).append((n, json.loads(est.read_text())["median"]["point_estimate"]))
if not series:
    raise SystemExit("no scaling results: run `cargo bench --bench scaling` first")


def fit(points):
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(t) for _, t in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


rows = ["operation,joints,median_ns,fitted_exponent"]
for what, pts in series.items():
    k = fit(pts)
    for n, t in pts:
        rows.append(f"{what},{n},{t:.1f},{k:.3f}")
    print(f"{what}: time ~ n^{k:.2f}  ({', '.join(f'{n}: {t / 1e3:.2f} us' for n, t in pts)})")
(out / "scaling.csv").write_text("\n".join(rows) + "\n")

# The log-log plot.
W, H, M = 640, 440, 60
all_n = [n for p in series.values() for n, _ in p]
all_t = [t for p in series.values() for _, t in p]
lx0, lx1 = math.log10(min(all_n)), math.log10(max(all_n))
ly0, ly1 = math.floor(math.log10(min(all_t))), math.ceil(math.log10(max(all_t)))
X = lambda n: M + (math.log10(n) - lx0) / (lx1 - lx0) * (W - 2 * M)
Y = lambda t: H - M - (math.log10(t) - ly0) / (ly1 - ly0) * (H - 2 * M)
colors = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"]
svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
       f'<rect width="{W}" height="{H}" fill="white"/>',
       f'<text x="{W / 2}" y="24" text-anchor="middle" font-size="15">Time against chain length (log-log)</text>']
for d in range(ly0, ly1 + 1):
    y = Y(10 ** d)
    svg.append(f'<line x1="{M}" x2="{W - M}" y1="{y}" y2="{y}" stroke="#ddd"/>')
    svg.append(f'<text x="{M - 6}" y="{y + 4}" text-anchor="end">1e{d - 9:+d} s</text>')
for n in sorted(set(all_n)):
    svg.append(f'<line x1="{X(n)}" x2="{X(n)}" y1="{M}" y2="{H - M}" stroke="#eee"/>')
    svg.append(f'<text x="{X(n)}" y="{H - M + 16}" text-anchor="middle">{n}</text>')
svg.append(f'<text x="{W / 2}" y="{H - 18}" text-anchor="middle">joints</text>')
for i, (what, pts) in enumerate(series.items()):
    c = colors[i % len(colors)]
    path = " ".join(f"{X(n):.1f},{Y(t):.1f}" for n, t in pts)
    svg.append(f'<polyline points="{path}" fill="none" stroke="{c}" stroke-width="2"/>')
    for n, t in pts:
        svg.append(f'<circle cx="{X(n):.1f}" cy="{Y(t):.1f}" r="3" fill="{c}"/>')
    svg.append(f'<text x="{M + 10}" y="{M + 16 * i}" fill="{c}">{what}: n^{fit(pts):.2f}</text>')
svg.append("</svg>")
(out / "figures").mkdir(parents=True, exist_ok=True)
(out / "figures" / "scaling.svg").write_text("\n".join(svg) + "\n")
print(f"wrote {out / 'scaling.csv'} and {out / 'figures' / 'scaling.svg'}")
