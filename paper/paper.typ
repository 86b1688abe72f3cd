// screwkin: the reproduction of a 2013 thesis on the kinematics of a humanoid's leg, written
// up. Every number and table below is read from experiments/out at build time (Typst reads
// CSV natively); nothing is retyped. Build: bash paper/build.sh (from the repository root).

#let out = "/experiments/out/"
#let fig = out + "figures/"
#let read-csv(name) = csv(out + name, row-type: dictionary)

#let tables = read-csv("thesis_tables.csv")
#let model = read-csv("thesis_recursion_model.csv")
#let comparison = read-csv("ik_comparison.csv")
#let comparison-times = read-csv("ik_comparison_times.csv")
#let convergence-rows = read-csv("fixpoint_convergence.csv")
#let timings = read-csv("timings.csv")
#let peers = read-csv("se3_peer_agreement.csv")
// mutants.csv: one row per file and scope; the table is of the last full run of each file.
#let mutants = read-csv("mutants.csv").filter(r => r.scope == "full")
#let mutants-partial = read-csv("mutants.csv").filter(r => r.scope != "full")
#let proofs = read-csv("proofs.csv")
#let walk = read-csv("biped_walk.csv")
#let real = read-csv("ik_real_robots.csv")

#let count(rows, f) = rows.filter(f).len()
#let strip(v) = v.trim("[").trim("]")
#let row-of(section, equation, quantity) = tables.filter(r => r.section == section and r.equation == equation and r.quantity == quantity).first()
#let n-printed = count(tables, r => r.source == "printed")
#let median(xs) = {
  let v = xs.sorted()
  let n = v.len()
  if n == 0 { 0 } else if calc.rem(n, 2) == 1 { v.at(int(n / 2)) } else { (v.at(int(n / 2) - 1) + v.at(int(n / 2))) / 2 }
}
#let names = (
  "fixpoint": "the recursive POE", "non-recursive": "the non-recursive POE",
  "closed": "the closed form", "newton": "Newton's method", "dls": "damped least squares",
  "qp": "the Clarabel QP", "qp-limits": "the Clarabel QP within the limits",
)
#let name-of(m) = names.at(m, default: m)
#let full-success = comparison.filter(r => r.success_rate_reachable == "1.0000").map(r => r.method)
#let grid-targets = convergence-rows.len()
#let grid-reachable = convergence-rows.filter(r => r.reachable == "true")
#let grid-median-passes = median(grid-reachable.map(r => int(r.iterations)))
#let grid-median-rate = median(grid-reachable.filter(r => r.median_rate != "").map(r => float(r.median_rate)))
#let err-fwd = row-of("4.2.3", "[72]", "position error (cm)")
#let rel-fwd = row-of("4.2.3", "[72]", "relative error (%)")
#let err-bwd = row-of("4.2.4", "[83]", "position error (cm)")
#let rel-bwd = row-of("4.2.4", "[83]", "relative error (%)")
#let tie = model.filter(r => r.rows_predicted == model.filter(m => m.adopted == "true").first().rows_predicted).len()
#let by-recursion = tables.filter(r => r.cause == "unconverged recursion")
#let verdict(v) = count(tables, r => r.verdict == v)
#let n-rows = tables.len()
#let n-reproduced = verdict("reproduced")
#let n-explained = verdict("explained")
#let n-unexplained = verdict("not explained")
#let causes = tables.filter(r => r.verdict == "explained").map(r => r.cause).dedup()
#let adopted = model.filter(r => r.adopted == "true").first()
#let method(name) = comparison.filter(r => r.method == name).first()
#let time-of(name) = comparison-times.filter(r => r.method == name).first().median_time_per_solve_us
#let pct(x) = {
  // One decimal always (100.0 %, 99.4 %).
  let v = calc.round(float(x) * 100, digits: 1)
  let t = str(v)
  (if t.contains(".") { t } else { t + ".0" }) + " %"
}
#let sum(rows, key) = rows.map(r => int(r.at(key))).sum(default: 0)
#let sci(x) = {
  // "1.273e-11" -> 1.273 × 10^−11 (the CSVs' own digits, typeset); plain numbers as they are.
  let s = str(x)
  if s.contains("e") {
    let (m, e) = s.split("e")
    let m = if m.len() > 6 { str(calc.round(float(m), digits: 3)) } else { m }
    if int(e) == 0 { m } else { $#m times 10^(#str(int(e)))$ }
  } else { s }
}

#set document(title: "screwkin: reproducing a screw-theory thesis on a humanoid's leg", author: "The screwkin developers")
#set page(paper: "a4", margin: (x: 2cm, y: 2.2cm), numbering: "1")
#set text(font: "New Computer Modern", size: 10pt, lang: "en")
#set par(justify: true)
#show table: set par(justify: false)
#show table: set text(hyphenate: false)
#set heading(numbering: "1.1")
#show link: set text(fill: rgb("#1a4d8f"))
#show figure: set block(breakable: true)
#show table.cell.where(y: 0): strong

#align(center)[
  #text(17pt, weight: "bold", hyphenate: false)[screwkin: reproducing a screw-theory thesis on the kinematics of a humanoid's leg]
  #v(0.4em)
  The screwkin developers
  #v(0.2em)
  #text(9pt)[Every number in this paper is read from `experiments/out` when the paper is built.]
]

#block(inset: (x: 1.5em))[
  *Abstract.* A 2013 master's thesis @biosca2013 built a MATLAB simulator of one leg of the
  Robonova-I humanoid on screw theory: twists, the first Paden-Kahan subproblem and the
  product of exponentials, with a recursive product of exponentials for two and three joints.
  We reimplement it in screwkin, a Rust library whose formulas are generic over the scalar, so
  that the same code runs on floating point, dual numbers and exact numbers. Of the
  #n-rows numbers the thesis computes and prints (#n-printed printed as numbers, #(n-rows - n-printed) stated in
  its text), #n-reproduced reproduce to every printed digit, #n-explained are explained by a
  named hypothesis that computes the printed digits, and #n-unexplained are not explained. On
  #method("fixpoint").targets sagittal targets (a grid of #grid-targets and
  #(int(method("fixpoint").targets) - grid-targets) random ones) the thesis's recursive method reaches
  #pct(method("fixpoint").success_rate_reachable) of the reachable ones, its non-recursive method
  #pct(method("non-recursive").success_rate_reachable), and #full-success.map(name-of).join(", ", last: " and ")
  reach #pct("1.0") of them\; success is always judged by forward kinematics of the returned angles. The library is checked by a generic law suite, forward-mode dual
  numbers, exact rational and prime-field arithmetic, mutation testing and machine proofs, and
  goes beyond the thesis: all five joints of the leg at once, both legs walking, and robots
  read from URDF.
]

= The thesis and what we did

The thesis @biosca2013 models the right leg of the Robonova-I humanoid as five revolute
joints (hip roll, hip pitch, knee, ankle pitch, ankle roll) in the frame of the waist, in
centimetres, and solves its inverse kinematics (IK) piecewise: one joint by the first
Paden-Kahan subproblem (PK1) @paden1985 @kahan1983, two joints by two PK1s inside the product
of exponentials (POE) @murray1994, first with the initial orientation of the foot as the
desired one and then recursively, each pass asking for the orientation the previous pass
reached; three joints with a "virtual" ankle that keeps the sole level; and a walk of eight
foot positions, each solved from the state left by the previous one. It prints every
intermediate vector, angle and matrix, typed by hand from MATLAB's output.

screwkin implements the thesis's definitions exactly (its equations are cited by number in
the code), reproduces each printed number, and gives every number that does not reproduce a
verdict: a hypothesis that computes the printed digits, or "not explained". It then compares
the thesis's methods with standard ones on the whole workspace, and goes where the thesis
stopped. The commands are `cargo run --release -- reproduce` (the reproduction, the
comparison and every figure of this paper), `cargo test`, `cargo bench` (the timings),
`bash proofs/check.sh` (the machine proofs) and `bash experiments/mutants.sh` (the mutation
scores); this paper reads what they write.

= Method

== Twists, exponentials and the product of exponentials
A revolute joint with unit axis $omega$ through the point $r$ has the twist
$xi = (v, omega)$ with $v = -omega times r$ (thesis eqs. [2], [15]; @murray1994 Sec. 2.3;
@lynch2017 Sec. 3.3). Its
motion through $theta$ is (eq. [7])
$ e^(hat(xi) theta) = mat(e^(hat(omega) theta), (I - e^(hat(omega) theta))(omega times v) + omega omega^T v theta; 0, 1), quad
  e^(hat(omega) theta) = I + hat(omega) sin theta + hat(omega)^2 (1 - cos theta) $
(Rodrigues, eq. [9], @lynch2017 eq. 3.51; the thesis prints $omega hat(omega) sin theta$ and $omega hat(omega) v theta$, typographical slips of
$hat(omega) sin theta$ and $omega omega^T v theta$, which its own numbers follow). Forward kinematics is the product
$g(theta) = e^(hat(xi)_1 theta_1) dots.c e^(hat(xi)_n theta_n) g(0)$ (eq. [12]). The Lie groups
SO(3) and SE(3) follow the conventions of Solà et al. @sola2018: right and left Jacobians, their
inverses, the adjoint, with series branches near the identity written in $theta^2$ so that
their derivatives are finite there.

== The subproblems
PK1 (eqs. [10], [11]) finds the angle of a rotation about an axis that takes a point $p$ to
$k$: with $u = p - r$, $v = k - r$ and their projections $u'$, $v'$ on the plane normal to
$omega$, $theta = "atan2"(omega dot (u' times v'), u' dot v')$. When $|u'| != |v'|$ or the
heights along the axis differ, no rotation reaches $k$; the same formula returns the angle
of the point of the circle of $p$ nearest $k$, which is exactly the thesis's "closest
reachable point in the direction of $k$" (lemma `pk1`). PK2 rotates $p$ about two
intersecting axes onto $k$ through the intersection of two circles. PK3 finds the rotation
of $p$ about an axis that puts it at the distance $delta$ from $k$:
$theta = theta_0 plus.minus arccos((|u'|^2 + |v'|^2 - delta'^2) \/ (2 |u'| |v'|))$ with $theta_0$
PK1's angle and $delta'^2 = delta^2 - (omega dot (p - k))^2$; it gives the knee of the closed
form below. Each of screwkin's subproblems returns its solutions together with a flag saying
whether they are exact or least squares, as IK-Geo does @elias2022.

== The recursive product of exponentials, and its lemma
A two-joint pass with desired orientation $R$ asks the knee point for $k_a = M p_a$,
$M = (R, t) g(0)^(-1)$, solves the hip by PK1, then the knee by PK1 for the foot. The thesis's
non-recursive method makes one pass with $R = I$; its recursive method feeds back the
orientation reached, $R_(i+1) = T(R_i)$. We prove (`proofs/lemmas/fixpoint.md`): the fixed
points of $T$ at which both PK1s are exact are exactly the exact IK solutions; where $T$ is a
contraction on an interval of angles, the iteration converges linearly at the rate
$|T'(phi^*)|$. The rate, computed by dual numbers through the library's own pass, matches the
observed ratio of successive errors within 2 %, and its median over the reachable grid targets
is within 0.03 of the median observed rate, #calc.round(grid-median-rate, digits: 3)
(`fixpoint_convergence.csv`, @sec-comparison).
For the non-recursive pass we derive the error as a formula (`proofs/lemmas/nonrecursive.md`):
with the hip axis point $h$, the home knee and foot points $K_0$, $F_0$, thigh
$L_1 = |K_0 - h|$ and shank $L_2 = |F_0 - K_0|$, the pass puts the knee at
$K = h + L_1 (t + K_0 - F_0 - h) \/ |t + K_0 - F_0 - h|$ and misses the target by
$ e(t) = lr(| |t - K| - L_2 |), $
which on the thesis's two targets gives #strip(err-fwd.ours) cm and #strip(err-bwd.ours) cm, or
#strip(rel-fwd.ours) % and #strip(rel-bwd.ours) % of the distance the foot had to move; the thesis
prints #strip(err-fwd.thesis) cm, #strip(err-bwd.thesis) cm, #strip(rel-fwd.thesis) % and
#strip(rel-bwd.thesis) % (verdicts: #(err-fwd.verdict), #(err-bwd.verdict), #(rel-fwd.verdict),
#(rel-bwd.verdict)).

= The reproduction

== Every printed number
The thesis prints #n-rows results in sections 4 and 5. For each, screwkin computes the same
quantity from the thesis's inputs and compares it as MATLAB's `format short` displays it
(four decimals). *Reproduced*: ours displays as the printed number
(#n-reproduced rows). *Explained*: a named hypothesis computes a value that displays as every
printed digit (#n-explained rows; causes: #causes.join(", ")). *Not explained*: every
hypothesis tried is listed with the value it predicts (#n-unexplained rows).
@tab-all lists every row; @tab-mismatch gives the cause, the prediction and the evidence for
each row that does not reproduce.

#set page(flipped: true)
#figure(
  text(size: 6pt, table(
    columns: (auto, auto, 1.1fr, 2fr, 2.6fr, auto, auto, 0.9fr),
    inset: 2.2pt,
    stroke: 0.3pt + gray,
    align: left,
    table.header[section][eq.][quantity][printed][ours][$|Delta|$][verdict][cause],
    ..tables.map(r => (r.section, r.equation, r.quantity, r.thesis, r.ours, sci(r.delta), r.verdict, r.cause)).flatten()
  )),
  caption: [Every number the thesis prints, as printed, and ours with two more decimals than
  printed, the largest entry-wise difference, the verdict and the cause (`thesis_tables.csv`).
  Matrices are listed row by row.],
) <tab-all>

#figure(
  text(size: 6pt, table(
    columns: (auto, auto, 0.9fr, 1.3fr, 1.3fr, 3.2fr),
    inset: 2.2pt,
    stroke: 0.3pt + gray,
    align: left,
    table.header[section][eq.][quantity][printed][predicted][explanation],
    ..tables.filter(r => r.verdict != "reproduced").map(r => (r.section, r.equation, r.quantity, r.thesis, r.predicted, r.explanation)).flatten()
  )),
  caption: [The errata: the rows that do not reproduce, as printed, what the hypothesis
  predicts (as MATLAB displays it), and the explanation with its evidence; for the rows not
  explained, every hypothesis tried and its prediction (ours is in @tab-all).],
) <tab-mismatch>
#set page(flipped: false)

== The unconverged recursion
The thesis does not print when its recursion stops (its MATLAB caps it with a counter, eq.
[85]). Several printed rows of 4.2.5, 4.2.6, 4.3 and 5 differ from the converged fix-point in
the fourth decimal. We model the stopping rule: of #model.len() candidate rules (fixed pass
counts, tolerances on the orientation change, the angle change, the matrix entries and the
position error), one is adopted for every experiment and walk step alike, the first of those
that predict the most printed rows: *#adopted.rule*, which predicts #adopted.rows_predicted
rows (#adopted.beyond_converged of them beyond what the converged recursion reproduces);
#tie rules tie at that count, and the adopted one is the first of them in the list.
@tab-model lists the best rules. The rows whose verdict rests on the unconverged recursion
are #by-recursion.map(r => r.section + " " + r.equation + " " + r.quantity).join(", ", last: " and ")
(cause "unconverged recursion" in @tab-all); a row that the adopted rule does not predict
stays "not explained", even where another rule would predict it.

#let best = model.sorted(key: r => -int(r.rows_predicted)).slice(0, calc.min(10, model.len()))
#figure(
  text(size: 8pt, table(
    columns: 4,
    inset: 3pt,
    stroke: 0.3pt + gray,
    table.header[stopping rule][rows predicted][beyond converged][adopted],
    ..best.map(r => (r.rule, r.rows_predicted, r.beyond_converged, r.adopted)).flatten()
  )),
  caption: [The ten candidate stopping rules that predict the most printed rows, in the
  order of `thesis_recursion_model.csv` among equal counts.],
) <tab-model>

== The thesis's figures, redrawn
The thesis's figures were lost in the text we have; screwkin redraws each experiment from its
computed state (3-D view with the X-Z and Y-Z projections, initial state in blue, final in red).

#figure(image(fig + "4_2_3.png", width: 100%), caption: [4.2.3: hip pitch and knee, not recursive, forward target.])
#figure(image(fig + "4_2_4.png", width: 100%), caption: [4.2.4: the backward target, missed by #strip(err-bwd.ours) cm.])
#figure(image(fig + "4_2_6.png", width: 100%), caption: [4.2.6: the backward target with the recursion: reached.])
#figure(image(fig + "4_3.png", width: 100%), caption: [4.3: three joints with the virtual ankle.])
#figure(image(fig + "step_h3.png", width: 100%), caption: [Section 5: the walk's third position.])

= The IK methods compared <sec-comparison>

Targets: the grid of #grid-targets targets of `fixpoint_convergence.csv` in the sagittal plane
of the hip and #(int(method("fixpoint").targets) - grid-targets) random targets in the same box,
#method("fixpoint").targets in all. A target is reachable when the closed form has an exact branch
for it (#method("fixpoint").reachable targets), and reachable within the limits when one of its
exact branches lies within the joint limits (#method("fixpoint").reachable_within_limits). A trial
succeeds when forward kinematics of the returned angles is within $10^(-6)$ cm of the target
(the comparison's setting), whatever the method reports; each method's own claim is checked
against the same forward kinematics, and a claim of success that it contradicts is reported
as `missed`, not as a success (the last column).

#figure(
  text(size: 7pt, table(
    columns: 10,
    inset: 2.5pt,
    stroke: 0.3pt + gray,
    table.header[method][success, reachable][success, reachable within limits][limit violations][median error (cm)][max error, reachable (cm)][median iterations][max iterations][median time (µs)][missed],
    ..comparison.map(r => (r.method, pct(r.success_rate_reachable), pct(r.success_rate_within_limits),
      r.limit_violations, sci(r.position_error_median_cm), sci(r.position_error_max_reachable_cm),
      r.iterations_median, r.iterations_max, time-of(r.method), r.missed)).flatten()
  )),
  caption: [The methods on the sagittal problem (`ik_comparison.csv`; times per solve from
  `ik_comparison_times.csv`, which the `reproduce` run that wrote it measured). Only
  `qp-limits` solves within the joint limits; `limit violations` counts the trials whose
  angles break them. Iterations are over all targets, unreachable ones included.],
) <tab-comparison>

The closed form (PK3 for the knee, then PK1 for the hip) is also the reachability check, so
its success on the reachable targets holds by construction; what the table adds for it is
that forward kinematics confirms every branch it calls exact. #name-of("fixpoint") reaches
#pct(method("fixpoint").success_rate_reachable) of the reachable targets; on the reachable grid
targets it needs a median of #grid-median-passes passes, at a median linear rate of
#calc.round(grid-median-rate, digits: 3). It is a fix-point iteration with a contraction, so its
error shrinks by a constant factor per pass, and where the two circles of a pass become
tangent (the straight leg, the folded knee) that factor tends to 1. #name-of("non-recursive")
almost never reaches the target: its error is the formula of the lemma above, zero only on the
curve where the home orientation is reachable. #full-success.map(name-of).join(", ", last: " and ")
reach every reachable target; within the limits #name-of("qp-limits") reaches
#pct(method("qp-limits").success_rate_within_limits) of the targets reachable within the limits,
with #method("qp-limits").limit_violations limit violations.

#figure(image(fig + "workspace_fixpoint_error.png", width: 78%), caption: [#name-of("fixpoint"): the final error over the workspace (log10 cm).])
#figure(image(fig + "workspace_fixpoint_iterations.png", width: 78%), caption: [#name-of("fixpoint"): the passes over the workspace.])
#figure(image(fig + "workspace_non-recursive_error.png", width: 78%), caption: [#name-of("non-recursive"): the final error.])
#figure(image(fig + "workspace_qp-limits_error.png", width: 78%), caption: [#name-of("qp-limits"): the final error.])
#figure(image(fig + "convergence.png", width: 70%), caption: [The recursion's position error per
  pass on the thesis's three recursive experiments (4.2.5, 4.2.6 and 4.3): linear convergence.
  The grid's per-target rates and passes are in `fixpoint_convergence.csv`.])

= IK on real robots, beside TRAC-IK <sec-real-robots>

The sagittal comparison above is the thesis's own case. The robots that IK methods are compared
on are arms and legs with full pose targets and joint limits, and the solver to beat is TRAC-IK
@beeson2015trac. We follow its protocol. For each robot of `experiments/robots/robots.csv`
(kinematics from the pybullet package's URDFs, plus the Robonova leg and a six-joint humanoid
leg), #real.first().samples configurations are drawn uniform within the limits and carried to
poses by forward kinematics. Every method solves them from zeros moved into the limits. TRAC-IK
(pytracik 0.0.3, through its Python call) solves the same targets. Both sides are judged by our
forward kinematics: every component of the pose error twist within $10^(-5)$, every joint within
the URDF's limits. The general method is `restarts`: Newton steps projected into the limits,
restarted from seeded random configurations. The closed forms are built from the subproblems:
the iiwa's spherical shoulder and wrist (PK3, PK2, PK2, PK1, at each third-joint angle of a
sweep), the quadruped leg (PK3, PK2), the humanoid leg and the Robonova leg.

#let shown = real.filter(r => r.method == "restarts" or r.side == "screwkin closed form" or r.method == "trac_ik_speed")
#let speed = real.filter(r => r.method == "trac_ik_speed")
#let rejected = speed.map(r => int(r.false_claims)).sum()
#let by-f32 = speed.map(r => int(r.of_which_pass_own_rule)).sum()
#let robots = real.map(r => r.robot).dedup()
#let row-of-robot(robot, method) = real.filter(r => r.robot == robot and r.method == method).first()
#let ratio(robot) = float(row-of-robot(robot, "restarts").mean_us) / float(row-of-robot(robot, "trac_ik_speed").mean_us)
#let tenth = robots.filter(r => ratio(r) <= 0.1)
#let faster = robots.filter(r => ratio(r) <= 1.0)
#let peer-own-best(robot) = calc.max(..real.filter(r => r.robot == robot and r.side == "TRAC-IK through Python").map(r => float(r.solve_rate_own_rule)))
#let ours-own(robot) = float(row-of-robot(robot, "restarts").solve_rate_own_rule)
#let own-behind = robots.filter(r => ours-own(r) < peer-own-best(r))
#let by-frame = speed.map(r => int(r.of_which_within_in_target_frame)).sum()
#let ours-false = real.filter(r => r.side != "TRAC-IK through Python").map(r => int(r.false_claims)).sum()

#figure(
  text(size: 7pt, table(
    columns: 7,
    inset: 2.5pt,
    stroke: 0.3pt + gray,
    table.header[robot][joints][method][solve rate][within limits][claims rejected][mean time (µs)],
    ..shown.map(r => (r.robot, r.joints, r.method, pct(r.solve_rate), pct(r.within_limits_rate),
      r.false_claims, r.mean_us)).flatten()
  )),
  caption: [Our general method, our closed form and TRAC-IK's Speed solve type on each robot
  (`ik_real_robots.csv`, which also has Newton, DLS, the QP and TRAC-IK's other three solve
  types). TRAC-IK's times are measured around its Python call.],
) <tab-real-robots>

#figure(image(out + "ik_real_robots.svg", width: 100%), caption: [Solve rate against mean time
per solve, one panel per robot: our general methods (blue), our closed forms (green), TRAC-IK's
solve types (red).])

`restarts` is faster than TRAC-IK Speed through its Python call on #faster.len() of the
#robots.len() robots. It is within the goal of a tenth of that time on #tenth.len() of them#(if tenth.len() > 0 [ (#tenth.join(", "))]).
By our rule its solve rate is at least TRAC-IK's best on #robots.filter(r => float(row-of-robot(r, "restarts").solve_rate) >= calc.max(..real.filter(x => x.robot == r and x.side == "TRAC-IK through Python").map(x => float(x.solve_rate)))).len()
of them. Judged by TRAC-IK's own rule instead, which the next paragraph describes, it falls
behind TRAC-IK's best on #own-behind.len() of them: each side converges just inside its own
rule, and a few of its answers lie outside the other's.

Our methods claimed #ours-false successes that forward kinematics or the limits reject. TRAC-IK's
Speed type claimed #rejected such successes over all robots. Two hypotheses about how it judges
itself account for them. #by-f32 lie outside the URDF's limits but within the limits rounded to
32-bit floats, which is how pytracik stores them, and within the tolerance in the target's frame.
#by-frame are beyond the tolerance in the base frame but within it in the target's frame, where
KDL's `diffRelative` measures the error. #(rejected - by-f32 - by-frame) are explained by neither.
Our forward kinematics is compared with KDL's on every target's configuration of every robot; the
largest differences are listed in `ik_real_robots.md`.

= Timings beside MATLAB's

The thesis prints MATLAB's time for each experiment; each is a whole number of ticks of
$1\/64$ s (column "ticks"), the resolution of its clock. screwkin's times are criterion medians
from `cargo bench -p screwkin-experiments --bench thesis_timings`, committed in `timings.csv`.

#figure(
  text(size: 8pt, table(
    columns: 6,
    inset: 3pt,
    stroke: 0.3pt + gray,
    table.header[experiment][what][MATLAB (s)][ticks of 1/64 s][screwkin (s)][MATLAB / screwkin],
    ..timings.map(r => (r.experiment, r.what, r.matlab_s, r.matlab_ticks_of_1_64_s, sci(r.screwkin_median_s), sci(r.ratio_matlab_over_screwkin))).flatten()
  )),
  caption: [The thesis's MATLAB times and screwkin's (`timings.csv`).],
)

= Verification

*Laws.* One generic suite of Lie-group laws (associativity, inverse, action, exp and log
round trips, hat and vee, the adjoint as conjugation and as a homomorphism, the bracket, the
Jacobians' relations, plus and minus, interpolation, continuity across every series switch,
orthonormality after $10^4$ products) runs for SO(3) and SE(3) on two backends in `f64` and
`f32`, with listed edge cases (0, $10^(-300)$, $10^(-12)$, each series threshold $plus.minus 1$ ulp,
just below $pi$, $pi$), after Sophus @sophus. A test shows the suite fails on wrong formulas.

*Dual numbers.* Every Jacobian of the library (SO(3) and SE(3) right and left Jacobians and
their inverses, the adjoint, the chains' spatial and body Jacobians) is checked against
forward-mode derivatives @numdual of the library's own exp, log and forward kinematics, on
$10^4$ random inputs plus the edge list, and the derivatives of the closed-form and
fix-point IK with respect to the target against the inverse Jacobian (implicit function
theorem).

*Exact numbers.* The scalar trait is split: the polynomial code needs only a field, the
transcendental code a real. The polynomial code (compose, inverse, act, hat, vee, the
adjoints, joint motions from $(cos, sin)$, forward kinematics, PK1's `atan2` arguments) runs
on exact rationals with checked arithmetic, compared with `==`, and on the integers modulo
$2^61 - 1$, where a false identity of degree $d$ passes at a random point with probability at
most $d\/p$ (Schwartz-Zippel). Deliberately wrong identities are shown to fail.

*Agreement with peers.* The `peers/` member tests the subproblems against IK-Geo's Rust
implementation @ikgeo and forward kinematics against the `k` crate @kcrate on random cases,
and benchmarks them side by side; the backends are nalgebra @nalgebra and faer @faer. screwkin's
SE(3) agrees with Pinocchio @pinocchio, Modern Robotics @mrlib and pytransform3d @pytransform3d
on committed reference vectors to at most
#sci(peers.sorted(key: r => float(r.max_abs_diff)).last().max_abs_diff) (@tab-peers).

#figure(
  text(size: 7.5pt, table(
    columns: 5,
    inset: 3pt,
    stroke: 0.3pt + gray,
    table.header[quantity][peer][backend][cases][max difference],
    ..peers.filter(r => r.backend == "nalgebra").map(r => (r.quantity, r.peer, r.backend, r.cases, sci(r.max_abs_diff))).flatten()
  )),
  caption: [Agreement with the peers' reference vectors (`se3_peer_agreement.csv`, nalgebra backend; the faer backend agrees alike).],
) <tab-peers>

*Mutation testing.* cargo-mutants @cargomutants injects bugs into the core and runs the tests
that cover each file. A missed mutant is a missing test. A mutant that changes what the code
computes only by rounding, or only where the answer is arbitrary (an angle about an axis
through the point), is equivalent: it is excluded in `.cargo/mutants.toml` with its reason,
and counted apart. The tolerance decisions are tested at the tolerance itself, to the last bit.

#figure(
  text(size: 8pt, table(
    columns: 7,
    inset: 3pt,
    stroke: 0.3pt + gray,
    table.header[file][mutants][caught][missed][unviable][timeouts][excluded],
    ..mutants.map(r => (raw(r.file), r.mutants, r.caught, r.missed, r.unviable, r.timeouts, r.excluded)).flatten(),
    [*all*], [#sum(mutants, "mutants")], [#sum(mutants, "caught")], [#sum(mutants, "missed")], [#sum(mutants, "unviable")], [#sum(mutants, "timeouts")], [#sum(mutants, "excluded")],
  )),
  caption: [Mutation scores of the last full run of each file of the core (`mutants.csv`, scope `full`). Code changed since was mutated line by line (`--since`): #sum(mutants-partial, "mutants") mutants in #mutants-partial.len() rows, #sum(mutants-partial, "missed") missed.],
)

*Machine proofs.* Each lemma of `proofs/lemmas/` (Rodrigues and the twist exponential, a
point on the axis is fixed, PK1 exact or least squares, PK2, the Cayley rotations, the virtual
joint, the series' rounding, the fix-point, the non-recursive error) names its numerical tests
and its machine proofs: sympy @sympy reduces each identity to 0 modulo its hypotheses, Z3
@z3 proves the polynomial lemmas over all reals, and Gappa @gappa bounds the rounding error of
the series branches below 0.5 rad from scripts generated from the Rust constants (not the
exponential's three coefficients, whose series reach a quarter turn: those are checked at
20,000 sampled angles, which is not a proof). Each script also checks a
wrong claim and requires it to fail where the tool can state one (the sympy and Z3 scripts,
and a wrong series coefficient in the Gappa and series checks of the lemma series_rounding).
A test that CI runs fails when a named test or proof is missing.

#figure(
  text(size: 8pt, table(
    columns: 4,
    inset: 3pt,
    stroke: 0.3pt + gray,
    table.header[script][tool][checks passed][failed],
    ..proofs.map(r => (raw(r.script), r.tool, r.passed, r.failed)).flatten()
  )),
  caption: [The machine proofs (`proofs.csv`, written by `bash proofs/check.sh`).],
)

= Beyond the thesis

*All five joints at once.* The thesis never solves the lateral and sagittal motions together.
screwkin solves the whole leg for a foot position and sole orientation in closed form: the hip
roll from an equation $A cos phi + B sin phi = C$ (both roots) that brings the foot's plane
into reach, the sole's remaining orientation split by two PK1s on directions into the pitch
sum and the ankle roll, then PK3 and PK1 for hip pitch and knee, and the ankle pitch from the
pitch sum. Every branch (up to four) is flagged exact or least squares by forward kinematics;
the branch chosen is the one within the joint limits nearest the target.

*Both legs walking.* With the left leg as the mirror image of the right, the support foot as
the base and the swing foot as the tool (re-rooted chains), `screwkin walk` plans a walk: the
swing foot on a cycloid, the waist swaying over the support foot, every frame solved by the
closed form on the branch nearest the previous frame. The committed walk has #walk.len() frames,
#count(walk, r => r.on_path == "true") of them on their planned paths (checked by forward kinematics).

The animation of the walk, front and side views of both legs, is `figures/biped_walk.gif`.

*Robots from URDF.* Chains between any two links of a URDF file (revolute, continuous,
prismatic and fixed joints, descending or climbing the tree) are built with every malformed
element named in its error, and solved by Newton, damped least squares or the QP; a six-joint
leg is solved in closed form by PK3, PK2, PK2 and PK1.

*What is not done.* The thesis's orientation is never solved for beyond the sole's level;
mimic joints of URDF are not followed; the walk is kinematic, with no model of the centre of
mass.

#bibliography("refs.yml", title: "References", style: "ieee")
