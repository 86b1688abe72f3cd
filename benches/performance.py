#!/usr/bin/env python3
"""The performance report of issue 12, from one session of the benches (benches/performance.sh
runs them first): reads the criterion medians under target/criterion and the non-timing
facts that `cargo run --release -p screwkin-experiments --example performance_facts` wrote
(target/performance/facts.csv), and writes

- experiments/out/performance.csv: goal, what, figure, unit, peer, peer figure, ratio,
  ratio_range (over the rounds, or "one run"), goal (as text), met (yes / no / "reported"
  for figures without a goal), every_round (for a goal judged on rounds: "met" when every
  round's ratio meets it, "missed" when none does, "split" when the rounds disagree, so that
  the verdict is the noise's; empty otherwise);
- experiments/out/performance.md: the same as a Markdown table, with the machine's clock and
  the date of the run.

Every ratio is screwkin's median over the peer's median in the same run. For the benches that
benches/performance.sh runs in rounds (target/performance/rounds/<k>: the Lie groups, the
subproblems and the leg's FK, the batch API, the IK methods, faer's and nalgebra's dense
solves), the ratio is the median of the
rounds' same-run ratios, its range over the rounds is reported beside it, and the figures are the medians over the rounds
of each side's criterion median (so figure / peer figure need not be the ratio). The rounds
are used only when the last one holds the same results as target/criterion (a `cargo bench`
run by hand after benches/performance.sh makes them stale: then every row is of that last
run). A figure that is missing (a bench not run) is reported as "not measured" and its goal
as not met.

Usage: python3 benches/performance.py   (after benches/performance.sh's benches)"""

import csv
import datetime
import json
import pathlib
import platform
import re
import statistics
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
CRITERION = ROOT / "target" / "criterion"
FACTS = ROOT / "target" / "performance" / "facts.csv"
ROUNDS = ROOT / "target" / "performance" / "rounds"
OUT = ROOT / "experiments" / "out"
MATLAB_WALK_S = 0.8906  # the thesis's printed time of the walk (THESIS-NOTES, chapter 5)


def median_ns(group, name, root=CRITERION):
    path = root / group / name / "new" / "estimates.json"
    if not path.exists():
        return None
    return json.loads(path.read_text())["median"]["point_estimate"]


def _round_dirs():
    """The rounds of benches/performance.sh, in order, if they are of the results in
    target/criterion: its last round's estimates of every bench it holds equal to those in
    target/criterion (else a later `cargo bench` has replaced them, and the rounds are stale)."""
    if not ROUNDS.is_dir():
        return []
    dirs = sorted((d for d in ROUNDS.iterdir() if d.is_dir() and d.name.isdigit()),
                  key=lambda d: int(d.name))
    if not dirs:
        return []
    last = dirs[-1]
    for est in last.glob("*/*/new/estimates.json"):
        now = CRITERION / est.relative_to(last)
        if not now.exists() or now.read_bytes() != est.read_bytes():
            print(f"benches/performance.py: {ROUNDS} is older than target/criterion "
                  f"({est.relative_to(last).parts[0]} differs); not using the rounds", file=sys.stderr)
            return []
    return dirs


ROUND_DIRS = _round_dirs()
middle = statistics.median


def in_rounds(group, ours_name, peer_name, peer_group=None):
    """(our figure, peer figure, [ratio of each round]) over the rounds in which both were
    measured, the figures the medians over those rounds; None when no round has both. The
    peer's bench is in `peer_group` when given, else in `group`."""
    peer_group = group if peer_group is None else peer_group
    pairs = [(median_ns(group, ours_name, d), median_ns(peer_group, peer_name, d))
             for d in ROUND_DIRS]
    pairs = [(a, b) for a, b in pairs if a is not None and b is not None]
    if not pairs:
        return None
    return middle([a for a, _ in pairs]), middle([b for _, b in pairs]), [a / b for a, b in pairs]


def facts():
    if not FACTS.exists():
        return {}
    with FACTS.open() as f:
        return {r["fact"]: r for r in csv.DictReader(f)}


def clock_ghz():
    """The clock this machine reports (first 'cpu MHz' of /proc/cpuinfo), in GHz."""
    try:
        text = pathlib.Path("/proc/cpuinfo").read_text()
        m = re.search(r"cpu MHz\s*:\s*([\d.]+)", text)
        return float(m.group(1)) / 1000 if m else None
    except OSError:
        return None


rows = []


def add(goal, what, figure, unit, peer, peer_figure, ratio, goal_text, met, spread="",
        every_round=""):
    rows.append(
        {
            "goal": goal,
            "what": what,
            "figure": "not measured" if figure is None else figure,
            "unit": unit,
            "peer": peer,
            "peer_figure": "" if peer_figure is None else peer_figure,
            "ratio": "" if ratio is None else f"{ratio:.3g}",
            "ratio_range": spread,
            "goal_text": goal_text,
            "met": met,
            "every_round": every_round,
        }
    )


def fmt(ns):
    return None if ns is None else f"{ns:.4g}"


def ratio_row(goal, what, ours, peer_name, peer, bound, direction="at most"):
    """A timing goal stated as a ratio screwkin / peer (at most `bound`), or as a speed-up
    peer / screwkin (at least `bound`, direction "speed-up"), from one run."""
    spread = "" if ours is None or peer is None else "one run"
    if ours is None or peer is None:
        text = f"speed-up at least {bound}x" if direction == "speed-up" else f"ratio at most {bound}"
        add(goal, what, fmt(ours), "ns", peer_name, fmt(peer), None, text, "no")
        return
    if direction == "speed-up":
        r = peer / ours
        add(goal, what, fmt(ours), "ns", peer_name, fmt(peer), r, f"speed-up at least {bound}x",
            "yes" if r >= bound else "no", spread)
    else:
        r = ours / peer
        add(goal, what, fmt(ours), "ns", peer_name, fmt(peer), r, f"ratio at most {bound}",
            "yes" if r <= bound else "no", spread)


def agreement(verdicts):
    """Whether the rounds agree on a goal: "met" when every round's ratio meets it, "missed"
    when none does, "split" otherwise."""
    if all(verdicts):
        return "met"
    return "split" if any(verdicts) else "missed"


def rounds_row(goal, what, group, ours_name, peer_label, peer_name, bound, direction="at most"):
    """A ratio goal screwkin / peer at most `bound` (or a speed-up peer / screwkin at least
    `bound`, direction "speed-up") from the rounds: met when the median of the rounds' ratios
    is, with `every_round` saying whether the rounds agree ([`agreement`]); from the last run
    alone when there are no rounds (then `every_round` is empty)."""
    found = in_rounds(group, ours_name, peer_name)
    if found is None:
        ratio_row(goal, what, median_ns(group, ours_name), peer_label, median_ns(group, peer_name),
                  bound, direction)
        return
    ours, peer, ratios = found
    if direction == "speed-up":
        ratios = [1 / r for r in ratios]
    r = middle(ratios)
    spread = f"{min(ratios):.3g} to {max(ratios):.3g} over {len(ratios)} rounds"
    if direction == "speed-up":
        add(goal, what, fmt(ours), "ns", peer_label, fmt(peer), r, f"speed-up at least {bound}x",
            "yes" if r >= bound else "no", spread, agreement([x >= bound for x in ratios]))
    else:
        add(goal, what, fmt(ours), "ns", peer_label, fmt(peer), r, f"ratio at most {bound}",
            "yes" if r <= bound else "no", spread, agreement([x <= bound for x in ratios]))


def rounds_report(goal, what, group, ours_name, peer_label, peer_name, goal_text, speed_up=False,
                  scale=1.0, unit_figure=None):
    """A ratio without a goal (met "reported"), from the rounds as `rounds_row` takes them:
    screwkin / peer (or peer / screwkin with `speed_up`), times `scale`; the figure is ours
    times `scale` unless `unit_figure` gives it."""
    found = in_rounds(group, ours_name, peer_name)
    if found is None:
        ours, peer = median_ns(group, ours_name), median_ns(group, peer_name)
        if ours is None or peer is None:
            add(goal, what, None, "ns", peer_label, fmt(peer), None, goal_text, "no")
            return
        ratios, spread = [ours / peer], "one run"
    else:
        ours, peer, ratios = found
        spread = None
    ratios = [(1 / r if speed_up else r) * (1 if speed_up else scale) for r in ratios]
    if spread is None:
        spread = f"{min(ratios):.3g} to {max(ratios):.3g} over {len(ratios)} rounds"
    figure = ours * scale if unit_figure is None else unit_figure
    add(goal, what, fmt(figure), "ns", peer_label, fmt(peer), middle(ratios), goal_text,
        "reported", spread)


# 1. Lie groups on the nalgebra backend against nalgebra's nearest types.
for group, peer in [("SO3", "nalgebra-Rotation3"), ("SE3", "nalgebra-Isometry3")]:
    for op in ["exp", "log", "compose", "act"]:
        g = f"{group} {op}"
        peer_name = peer
        if group == "SE3" and op == "exp":
            peer_name = "nalgebra-Isometry3-new"
        if group == "SE3" and op == "log":
            peer_name = "nalgebra-Isometry3-parts"
        rounds_row("lie", f"{g} (nalgebra backend)", g, "screwkin-nalgebra", peer_name, peer_name,
                   1.0)
    # compose amortised: 32 successive products, one of which re-orthonormalises.
    g = f"{group} compose x32"
    rounds_row("lie", f"{g}: 32 successive products (nalgebra backend)", g, "screwkin-nalgebra",
               peer, peer, 1.0)

# The exponentials at 2.47 rad, above EXP_SERIES_THRESHOLD (the figures above are at 1.39 rad,
# where the coefficients take their series): reported beside the goal's rows.
for group, peer in [("SO3", "nalgebra-Rotation3"), ("SE3", "nalgebra-Isometry3-new")]:
    g = f"{group} exp 2.47 rad"
    rounds_report("lie", f"{g} (nalgebra backend; above the exponential's series, a quarter turn)",
                  g, "screwkin-nalgebra", peer, peer,
                  "reported: the goal's row above is at 1.39 rad")
# The logarithms at 2.47 rad, above 2 pi / 3 (LOG_SYMMETRIC_BRANCH_COS), where the axis is read
# from the symmetric part (the goal's rows are at 1.39 rad, read from the skew part).
for group, peer in [("SO3", "nalgebra-Rotation3"), ("SE3", "nalgebra-Isometry3-parts")]:
    g = f"{group} log 2.47 rad"
    rounds_report("lie", f"{g} (nalgebra backend; above 2 pi / 3, the symmetric part's axis)",
                  g, "screwkin-nalgebra", peer, peer,
                  "reported: the goal's row above is at 1.39 rad")

# 2. The faer backend against the nalgebra backend.
for group in ["SO3", "SE3"]:
    for op in ["exp", "log", "compose", "act"]:
        g = f"{group} {op}"
        rounds_row("faer", f"{g} (faer backend)", g, "screwkin-faer", "screwkin-nalgebra",
                   "screwkin-nalgebra", 3.0)
# faer's dense solves against nalgebra's DMatrix on the scaling bench's chains (the solves
# inside Newton and DLS, on the 6 x n spatial Jacobian), 5 to 1280 joints. The goal is that
# faer is put to work where it wins: the Newton and DLS steps take faer's solve from the
# crossover constants of src/backend/dense.rs (read from there) and nalgebra's below; a row is
# met when the library the step takes at that size is the faster one: by the median of the
# rounds' same-run ratios (benches/performance.sh runs these solves in every round, faer's and
# nalgebra's back to back), by one run when there are no rounds.
DENSE_RS = (ROOT / "src" / "backend" / "dense.rs").read_text()


def crossover(name):
    m = re.search(rf"pub const {name}: usize = (\d+);", DENSE_RS)
    return int(m.group(1)) if m else None


def step_takes_the_faster(ratio, takes):
    """A dense-solve row's goal, for one ratio faer / nalgebra: at most 1 exactly where the
    step takes faer's (`takes`, "faer" or "nalgebra")."""
    return (ratio <= 1.0) == (takes == "faer")


for what, label, const in [("pinv", "SVD pseudo-inverse solve", "FAER_PSEUDO_INVERSE_FROM_COLUMNS"),
                           ("dls", "damped least-squares solve", "FAER_DAMPED_FROM_COLUMNS")]:
    start = crossover(const)
    sizes = [(n, "scaling", f"n{n:03}") for n in [5, 10, 20, 40, 80]]
    sizes += [(n, "crossover", f"n{n:04}") for n in [160, 320, 640, 1280]]
    for n, prefix, name in sizes:
        ours = median_ns(f"{prefix} {what} faer", name)
        peer = median_ns(f"{prefix} {what} nalgebra", name)
        takes = "faer" if start is not None and n >= start else "nalgebra"
        goal_text = f"the step takes {takes}'s here ({const} = {start}): that one faster"
        if ours is None or peer is None or start is None:
            add("faer dense", f"{label}, 6 x {n} Jacobian, faer", fmt(ours), "ns",
                "nalgebra DMatrix", fmt(peer), None, goal_text, "no")
            continue
        found = in_rounds(f"{prefix} {what} faer", name, name, f"{prefix} {what} nalgebra")
        every = ""
        if found is None:
            r, spread = ours / peer, "one run"
        else:
            ours, peer, ratios = found
            r = middle(ratios)
            spread = f"{min(ratios):.3g} to {max(ratios):.3g} over {len(ratios)} rounds"
            every = agreement([step_takes_the_faster(x, takes) for x in ratios])
        met = step_takes_the_faster(r, takes)
        add("faer dense", f"{label}, 6 x {n} Jacobian, faer", fmt(ours), "ns", "nalgebra DMatrix",
            fmt(peer), r, goal_text, "yes" if met else "no", spread, every)

# 3. The subproblems against ik-geo, the leg's FK against the k crate.
for pk in ["PK1", "PK2", "PK3"]:
    rounds_row("subproblems", pk, pk, "screwkin-nalgebra", "ik-geo", "ik-geo", 1.0)
rounds_row("fk", "leg FK (5 joints)", "leg FK", "screwkin-nalgebra", "k-SerialChain",
           "k-SerialChain", 0.25)

# 4. The walk against MATLAB's printed time; the closed form against the fix-point.
walk = median_ns("thesis 5", "screwkin")
ratio_row("walk", "the thesis's walk (8 positions)", walk, "MATLAB (thesis, printed)",
          MATLAB_WALK_S * 1e9, 1e-5)
# Beyond the goal (which is of the thesis's method): the same eight positions by the closed
# form, each from the home pose (the walk's absolute angles, experiments/tests/walk_closed_form.rs).
closed_walk = median_ns("thesis 5", "closed-form")
add("walk", "the walk's 8 positions by the closed form (each from the home pose; not the "
    "thesis's method, so not the goal's figure)", fmt(closed_walk), "ns", "MATLAB (thesis, printed)",
    fmt(MATLAB_WALK_S * 1e9), None if closed_walk is None else closed_walk / (MATLAB_WALK_S * 1e9),
    "reported (the goal above, 1e-05, is for the thesis's method)",
    "reported" if closed_walk is not None else "no", "" if closed_walk is None else "one run")
rounds_row("closed form", "closed form vs fix-point (target of 4.2.3)", "IK solve", "closed",
           "fix-point", "fixpoint", 0.1)
rounds_row("closed form", "closed form vs fix-point, stack-held entry points (*_no_heap)",
           "IK solve", "closed-no-heap", "fix-point (no heap)", "fixpoint-no-heap", 0.1)

# 5. The Clarabel QP against DLS.
rounds_row("qp", "Clarabel QP, no limits", "IK solve", "qp", "DLS", "dls", 5.0)
rounds_row("qp", "Clarabel QP, joint limits", "IK solve", "qp-limits", "DLS", "dls", 5.0)

# 6. Heap allocations per call.
f = facts()
# The closed form and the fix-point meet the goal by their stack-held entry points
# (`*_no_heap`); the Vec-returning ones (every branch, every pass) are reported beside them.
for what in ["SO3 exp", "SO3 log", "SO3 compose", "SE3 exp", "SE3 log", "PK1", "PK2", "PK3",
             "leg FK", "closed form (no heap)", "fix-point (no heap)", "closed form",
             "fix-point", "SO3 exp (faer backend)", "SO3 log (faer backend)",
             "SO3 compose (faer backend)", "leg FK (faer backend)"]:
    r = f.get(f"{what} allocations")
    n = None if r is None else float(r["value"])
    label = what if "faer" in what else f"{what} (nalgebra backend)"
    reported = what in ("closed form", "fix-point")
    if reported:
        label = f"{what}, every branch or pass in a Vec (nalgebra backend)"
    met = "reported" if reported else ("no" if n is None or n != 0 else "yes")
    add("no allocation", f"{label}: heap allocations per call", None if r is None else f"{n:g}",
        "allocations", "", None, None, "reported" if reported else "0", met)

# 7. Batch throughput on all cores: the goal on the stack-held entry points (no allocation per
# target); the Vec-returning ones, whose allocations contend between the threads, and the
# same API on pure arithmetic (the speed-up two threads of this machine give in this run)
# reported beside.
for g in ["batch closed form (no heap)", "batch fix-point (no heap)"]:
    rounds_row("batch", f"{g}, parallel vs serial", g, "parallel", "serial (1 thread)", "serial",
               1.8, "speed-up")
for g, what in [("batch closed form", "batch closed form, every branch in a Vec"),
                ("batch fix-point", "batch fix-point, every pass in a Vec"),
                ("batch ceiling", "batch reference: the same API on 400 dependent multiply-adds "
                 "a target (no memory but the thread's stack, no allocation; not an upper bound)")]:
    rounds_report("batch", f"{what}, parallel vs serial", g, "parallel", "serial (1 thread)",
                  "serial", "reported: the speed-up", speed_up=True)

# 7b. The noise of a same-run ratio: identical code under two names, measured as every pair
# is (benches/lie_groups.rs, peers/benches/subproblems_and_fk.rs).
# (criterion writes the groups "A/A ..." to the folders "A_A ...")
for g, what in [("A_A compose", "A/A: nalgebra's Rotation3 product under two names"),
                ("A_A PK1", "A/A: screwkin's PK1 under two names")]:
    rounds_report("noise", what, g, "second", "the same code, first", "first",
                  "reported: the spread of a ratio of identical code")

# 7c. Floors: the part of a method's time that no implementation of it removes, timed alone
# (experiments/src/floors.rs). The libm calls of the thesis's walk, of the closed form and
# of the fix-point (recorded on the counting scalar, replayed alone); Clarabel's time on the
# QP baseline's iterations.
WALK_GOAL_NS = MATLAB_WALK_S * 1e9 * 1e-5


def fact_int(key):
    r = f.get(key)
    return None if r is None else int(float(r["value"]))


def calls_note(key):
    r = f.get(key)
    return "" if r is None else f" ({r['note']})"


walk_libm = median_ns("thesis 5", "libm-calls-alone")
add("floor", f"the walk's {fact_int('walk libm calls')} libm calls alone, the thesis's method"
    f"{calls_note('walk libm calls')}", fmt(walk_libm), "ns", "the goal's 8.9 us",
    fmt(WALK_GOAL_NS), None if walk_libm is None else walk_libm / WALK_GOAL_NS,
    "reported: a floor under the walk by the thesis's method on glibc's functions (above 1: "
    "the goal is below it)", "reported" if walk_libm is not None else "no",
    "" if walk_libm is None else "one run")
rounds_report("floor", f"the closed form's {fact_int('closed-no-heap libm calls')} libm calls "
              f"alone{calls_note('closed-no-heap libm calls')}, against the whole fix-point (no heap)",
              "IK solve", "closed-no-heap-libm-alone", "fix-point (no heap)", "fixpoint-no-heap",
              "reported: a floor under the closed form / fix-point ratio (below 0.1: the goal is "
              "not ruled out by it)")
rounds_report("floor", f"the fix-point's {fact_int('fixpoint-no-heap libm calls')} libm calls "
              f"alone{calls_note('fixpoint-no-heap libm calls')}, against the whole fix-point (no heap)",
              "IK solve", "fixpoint-no-heap-libm-alone", "fix-point (no heap)", "fixpoint-no-heap",
              "reported: the share of libm in the fix-point")
k_first, k_all = fact_int("first QP interior-point iterations"), fact_int("qp-limits interior-point iterations")
if k_first and k_all:
    rounds_report("floor", f"Clarabel alone: the QP baseline's {k_all} interior-point iterations "
                  f"(over {fact_int('qp-limits QPs')} QPs, with limits) at the time per iteration "
                  f"of its first QP ({k_first} iterations) solved alone, against DLS",
                  "IK solve", "clarabel-first-qp-alone", "DLS", "dls",
                  "reported: a floor under the QP / DLS ratio (above 5: the goal is below it)",
                  scale=k_all / k_first)
else:
    add("floor", "Clarabel alone", None, "ns", "DLS", None, None, "reported", "no")
# The same first QP at the report's loosest settings (floors::loosest_settings), once for each
# QP of the solve: an estimate (not a floor) of what looser settings leave of Clarabel's share.
k_loose, n_qps = fact_int("first QP interior-point iterations at the loosest settings"), fact_int("qp-limits QPs")
if k_loose and n_qps:
    rounds_report("floor", f"Clarabel alone at the report's loosest settings, {k_loose} interior-point "
                  f"iterations{calls_note('first QP interior-point iterations at the loosest settings')}, "
                  f"once for each of the solve's {n_qps} QPs, against DLS",
                  "IK solve", "clarabel-first-qp-alone-loosest", "DLS", "dls",
                  "reported: an estimate, not a floor, of Clarabel's share at these settings "
                  "(the later QPs, and a solve on another path, may take fewer iterations)",
                  scale=n_qps)
else:
    add("floor", "Clarabel alone at its loosest settings", None, "ns", "DLS", None, None,
        "reported", "no")

# 8. Scaling exponents (benches/scaling.py writes scaling.csv).
scaling = OUT / "scaling.csv"
if scaling.exists():
    seen = set()
    with scaling.open() as s:
        for r in csv.DictReader(s):
            if r["operation"] not in seen:
                seen.add(r["operation"])
                add("scaling", f"{r['operation']}: fitted exponent k of time ~ n^k (5 to 80 joints)",
                    r["fitted_exponent"], "exponent", "", None, None, "reported", "reported")
else:
    add("scaling", "scaling exponents", None, "", "", None, None, "reported", "no")

# 9. The limit: operations at one per cycle.
ghz = clock_ghz()
# The walk (the thesis's method, one run): its operations at one per cycle beside the goal's
# 8.9 us (a limit the issue itself names, not a floor: a CPU may do more than one a cycle).
for what, group, name in [("PK1", "PK1", "screwkin-nalgebra"), ("leg FK", "leg FK", "screwkin-nalgebra"),
                          ("walk", "thesis 5", "screwkin")]:
    label = "the thesis's walk (8 positions, its method)" if what == "walk" else what
    r = f.get(f"{what} flops")
    timed_in_rounds = [m for m in (median_ns(group, name, d) for d in ROUND_DIRS) if m is not None]
    t = middle(timed_in_rounds) if timed_in_rounds else median_ns(group, name)
    if r is None or ghz is None:
        add("limit", f"{label}: floating-point operations", None, "", "", None, None, "reported", "no")
        continue
    ops = int(r["value"])
    elementary = int(f[f"{what} elementary"]["value"])
    limit_ns = ops / ghz
    add("limit", f"{label}: + - * / sqrt counted by the counting scalar ({elementary} "
        "libm calls besides, not counted)",
        str(ops), "operations", f"time of one operation per cycle at {ghz:.2f} GHz (clock as "
        "/proc/cpuinfo reports it)", f"{limit_ns:.4g}",
        None if t is None else t / limit_ns,
        "reported: ratio = measured time / that time (below 1: more than one operation a cycle, "
        "by SIMD and two floating-point units)", "reported")

walk = f.get("walk passes")
if walk:
    add("walk", f"the walk's fix-point passes ({walk['note']})", walk["value"], "passes", "", None,
        None, "reported", "reported")

# 10. Drift of long products.
for key, what in [("drift compose", "SO3::compose (re-orthonormalised every 32 products), the largest along the chain"),
                  ("drift plain", "bare matrix products"),
                  ("drift every", "re-orthonormalised after every product")]:
    r = f.get(key)
    add("drift", f"max |R^T R - I| after 10^6 products: {what}", None if r is None else r["value"],
        "", "", None, None, "reported", "reported" if r else "no")

if not any(r["figure"] != "not measured" and r["unit"] == "ns" for r in rows):
    # Nothing timed (no target/criterion): do not overwrite the committed report with blanks.
    sys.exit("benches/performance.py: no criterion results in target/criterion; run `bash benches/performance.sh`")
OUT.mkdir(parents=True, exist_ok=True)
fields = ["goal", "what", "figure", "unit", "peer", "peer_figure", "ratio", "ratio_range",
          "goal_text", "met", "every_round"]
with (OUT / "performance.csv").open("w", newline="") as out:
    w = csv.DictWriter(out, fieldnames=fields, lineterminator="\n")
    w.writeheader()
    w.writerows(rows)

timed = [r for r in rows if r["met"] in ("yes", "no")]
met = sum(r["met"] == "yes" for r in timed)
in_rounds_rows = [r for r in timed if r["every_round"]]
agreed = {k: sum(r["every_round"] == k for r in in_rounds_rows) for k in ("met", "missed", "split")}
lines = [
    "# Performance (issue 12)",
    "",
    f"Run {datetime.date.today().isoformat()} on {platform.machine()}, "
    f"{'%.2f GHz' % ghz if ghz else 'clock unknown'} as reported by /proc/cpuinfo; "
    "criterion medians, ratio = screwkin / peer in the same run "
    "(for the batch rows, the speed-up serial / parallel). "
    + (f"The Lie-group, subproblem, leg-FK, batch and IK-method benches ran in {len(ROUND_DIRS)} "
       "rounds: their "
       "ratio is the median of the rounds' ratios, with its range, and their figures the medians "
       "over the rounds (so figure / peer figure need not be the ratio); the other rows are of "
       "one run. " if ROUND_DIRS else "Every row is of one run. ")
    + "Regenerate: `bash benches/performance.sh`.",
    "",
    f"Goals met: {met} of {len(timed)}."
    + (f" Of the {len(in_rounds_rows)} goals judged on the rounds' median, {agreed['met']} were met in "
       f"every round, {agreed['missed']} missed in every round, and {agreed['split']} split (some "
       "rounds met the goal and some did not: the median's verdict there is within the run's "
       "noise; see the A/A rows)." if in_rounds_rows else ""),
    "",
    "| what | figure | unit | peer | peer figure | ratio | ratio's range | goal | met | every round |",
    "|---|---:|---|---|---:|---:|---|---|---|---|",
]
for r in rows:
    cell = {k: str(v).replace("|", "\\|") for k, v in r.items()}
    lines.append(
        f"| {cell['what']} | {cell['figure']} | {cell['unit']} | {cell['peer']} | {cell['peer_figure']} | "
        f"{cell['ratio']} | {cell['ratio_range']} | {cell['goal_text']} | {cell['met']} | "
        f"{cell['every_round']} |"
    )
(OUT / "performance.md").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
missing = [r["what"] for r in rows if r["figure"] == "not measured"]
if missing:
    print(f"\nnot measured (run the benches first): {', '.join(missing)}", file=sys.stderr)
