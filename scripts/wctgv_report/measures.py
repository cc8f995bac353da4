"""The measures the figures and the findings share: kinetic-energy change, stability class,
running noise, the classic/wc pairs, the work-precision comparison."""
import math

import numpy as np

from .formatting import KEY_SHORT, fmt, fmt_re
from .values import distinct, finite, group_by, num, same_value

# Thresholds of the stability classes (stated in the definitions and the map's legend).
KE_DEGRADED = 0.10  # |ke change from t = 0 minus the exact change| past this: degraded
U_DEGRADED = 0.10   # U_L2rel past this: degraded
# The noise ratio wc/classic expected by the benchmark is about Ma; beyond TOO_COARSE the wc
# start is barely quieter than the classic one: the discretisation error sets both.
TOO_COARSE = 0.5
# The order a second-order finite-volume scheme should show (Gauss linear, backward).
EXPECTED_ORDER = {"sonicLiquidFoam": 2.0, "rhoPimpleFoam": 2.0}


def noise_groups(study):
    """Pairs of classic and wc runs that differ in nothing else: the benchmark's comparison."""
    others = [k for k in study.vary if k != "initialState"]
    for k in ("mach", "reynolds"):
        if k not in others:
            others.insert(0 if k == "mach" else 1, k)
    def key(r):
        mine = study.relevant(others, r.solver)
        return (r.solver,) + tuple(r.p(k) if k in mine else None for k in others)
    groups = group_by(study.runs, key)
    order = study.solvers()
    groups.sort(key=lambda g: order.index(g[0][0]))  # stable: each solver's rows together
    return others, groups


def fixed_matches(fixed, run):
    return all(same_value(run.p(k), v) for k, v in fixed.items() if k in run.params)


def order_label(study, o):
    fixed = o.get("fixed") or {}
    fixed = {k: fixed[k] for k in study.relevant(list(fixed), o.get("solver"))}
    return ", ".join(f"{KEY_SHORT.get(k, k)}={fmt_re(v) if k == 'reynolds' else fmt(v)}"
                     for k, v in fixed.items())


def study_const(study, key):
    """The value of a key every run shares (None when runs differ or none has it)."""
    vals = distinct([r.p(key) for r in study.runs if key in r.params])
    return vals[0] if len(vals) == 1 else None


def ke_change(r):
    """(ke(t_end) - ke(0)) / ke(0) and the exact change F(t_end)^2 - 1, from the series."""
    if not r.has_series("ke"):
        return None, None
    ke, t = r.series["ke"], r.series["time"]
    if not (len(ke) and finite(ke[0]) and ke[0] > 0 and finite(ke[-1])):
        return None, None
    exact = None
    if r.has_series("ke_exact") and finite(r.series["ke_exact"][0]) and r.series["ke_exact"][0] > 0:
        exact = float(r.series["ke_exact"][-1] / r.series["ke_exact"][0] - 1)
    return float(ke[-1] / ke[0] - 1), exact


def classify(r):
    """'blown up', 'degraded' or 'accurate' (see the definitions), or 'not run'."""
    if r.status == "failed":
        return "blown up"
    if not r.ok:
        return "not run"
    change, exact = ke_change(r)
    u = r.last("U_L2rel")
    if change is not None and abs(change - (exact or 0.0)) > KE_DEGRADED:
        return "degraded"
    if finite(u) and u > U_DEGRADED:
        return "degraded"
    return "accurate"


def running_noise(r):
    """The acoustic-noise measure accumulated up to each time: its last value is acousticNoise.

    Same definition as the toolkit's: RMS over the written times of (p_c - p_c,exact) / (F^2/2),
    with F^2/2 = 2 ke_exact.
    """
    s = r.series
    e = (s["pCentre"] - s["pCentre_exact"]) / (2.0 * s["ke_exact"])
    rms = np.sqrt(np.cumsum(e * e) / np.arange(1, len(e) + 1))
    return np.where(rms > 0, rms, np.nan)  # t = 0 has no error yet: nothing to put on a log axis


def acoustic_period(mach):
    """The period of the loudest sound at the centre: the classic start's error mode
    cos 2X + cos 2Y, |k| = 4 pi, f = c0 |k| / 2 pi = 2 / Ma (c0 = 1 / Ma): Ma / 2."""
    return num(mach) / 2.0


def centre_error_curve(r):
    """(t, (p_c - p_c,exact) / p_c,exact, source) of a run: from its per-step history
    (centre.csv, source "history") where it has one, else from the written times (results.csv,
    "writes"); None where it has neither."""
    if r.history is not None:
        h = r.history
        return h["time"], (h["pCentre"] - h["pCentreExact"]) / h["pCentreExact"], "history"
    if r.has_series("pCentre_relerr"):
        return r.series["time"], r.series["pCentre_relerr"], "writes"
    return None


def points_per_period(r, t):
    """How many of a curve's points fall in one acoustic period (acoustic_period) where they are
    sparsest: below 2 the curve cannot show the ringing (Nyquist), the benchmark's figure needs
    about 10."""
    steps = np.diff(np.asarray(t, dtype=float))
    steps = steps[steps > 0]
    if not len(steps) or not finite(r.p("mach")):
        return None
    return float(acoustic_period(r.p("mach")) / steps.max())


def mode_label(k):
    """|k|/2 pi of a mode as the wavevector's integers give it: 2, √8, √10, 4, √20."""
    q2 = (num(k) / (2 * math.pi)) ** 2
    n = round(q2)
    if abs(q2 - n) > 1e-6 * max(1.0, q2):
        return fmt(math.sqrt(q2))
    root = math.isqrt(n)
    return str(root) if root * root == n else f"√{n}"


def nearest_mode(f, modes):
    # Every mode, (1,3) too: its standing-wave pattern is zero at the centre, but the vortex
    # advects it into patterns that are not (src/metrics/centre_spectrum.hpp).
    known = [m for m in modes if finite(m["frequency"])]
    return min(known, key=lambda m: abs(m["frequency"] - f)) if known and finite(f) else None


def work_points(study):
    """The ok runs with a wall time and a velocity error: the work-precision figure's points."""
    return [r for r in study.runs if r.ok and finite(r.wall_s) and r.wall_s > 0
            and finite(r.last("U_L2")) and r.last("U_L2") > 0]


def work_curves(study, pts):
    """[(solver, variant values), runs in order of resolution]: one curve per solver and values
    of the other varied parameters it reads, as the work-precision figure draws them."""
    rest = [k for k in study.vary if k != "cells"]
    groups = group_by(pts, lambda r: (r.solver,) + tuple(r.p(k) for k in
                                                          study.relevant(rest, r.solver)))
    return [(key, sorted(grp, key=lambda r: num(r.p("cells")))) for key, grp in groups]


def time_to_reach(curve, level):
    """The wall time at which a curve (runs in order of resolution) first reaches U_L2 <= level,
    interpolated linearly in log(time) against log(error) between the two runs either side of
    it; None where no run of the curve reaches the level. Not the time of the first run below
    the level: a run just above it and a much finer one well below would say that reaching it
    costs the finer run's time."""
    pts = [(r.wall_s, r.last("U_L2")) for r in curve]
    if pts[0][1] <= level:
        return float(pts[0][0])
    for (t0, e0), (t1, e1) in zip(pts, pts[1:]):
        if e1 <= level < e0:
            f = math.log(e0 / level) / math.log(e0 / e1)
            return math.exp(math.log(t0) + f * (math.log(t1) - math.log(t0)))
    return None


def stops_converging(curve):
    """The index of the first run of a curve whose error is not below the one before it (the
    refinement that buys nothing), or None while every refinement lowers the error."""
    for i in range(1, len(curve)):
        if curve[i].last("U_L2") >= curve[i - 1].last("U_L2"):
            return i
    return None


def work_precision_winner(study, pts):
    """At the smallest error every solver reaches, the solver that gets there in least wall
    time, each solver's time interpolated along its curves (time_to_reach)."""
    by = {s: [r for r in pts if r.solver == s] for s in study.solvers(pts)}
    if len(by) < 2:
        return f"only one solver ({next(iter(by))})"
    lo = {s: min(r.last("U_L2") for r in rs) for s, rs in by.items()}
    hi = {s: max(r.last("U_L2") for r in rs) for s, rs in by.items()}
    level = max(lo.values())
    if level > min(hi.values()):
        ranges = ", ".join(f"{s} {fmt(lo[s])}..{fmt(hi[s])}" for s in by)
        return f"no overlap (U_L2 ranges: {ranges})"
    curves = work_curves(study, pts)
    cost = {}
    for s in by:
        times = [time_to_reach(c, level) for key, c in curves if key[0] == s]
        cost[s] = min(t for t in times if t is not None)
    best = min(cost, key=cost.get)
    times = ", ".join(f"{s} {fmt(cost[s])} s" for s in by)
    return (f"{best} is faster at U_L2 <= {fmt(level)} ({times}; each solver's time interpolated "
            "log-log between its runs)")


def convergence_stops(study, pts):
    """'solver (variant) stops converging past N = n (U_L2 a to b)' for each curve that does."""
    rest = [k for k in study.vary if k != "cells"]
    out = []
    for key, curve in work_curves(study, pts):
        i = stops_converging(curve)
        if i is None:
            continue
        variant = study.label(curve[0], rest, solver=False, fallback=False)
        out.append(f"{key[0]}{f' ({variant})' if variant else ''} stops converging past "
                   f"N = {fmt(curve[i - 1].p('cells'))} (U_L2 {fmt(curve[i - 1].last('U_L2'))} "
                   f"at N = {fmt(curve[i - 1].p('cells'))}, {fmt(curve[i].last('U_L2'))} at "
                   f"N = {fmt(curve[i].p('cells'))})")
    return out
