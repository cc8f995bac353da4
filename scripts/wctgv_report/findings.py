"""The key findings: sentences made from the numbers, with the expected value and the caveat,
and the definitions of every measure they and the figures use."""
import math

from .formatting import KEY_SHORT, Table, cells_text, fmt, fmt_re, g4, pct
from .measures import (EXPECTED_ORDER, KE_DEGRADED, TOO_COARSE, U_DEGRADED, classify, ke_change,
                       mode_label, nearest_mode, noise_groups, order_label, study_const,
                       work_precision_winner, convergence_stops, work_points)
from .values import distinct, finite, group_by, jsonable, num

MAX_ORDER_FINDINGS = 8


class Finding:
    """One finding: a sentence made from the numbers, the measured value beside the expected
    one where theory gives one, and its caveat where one applies."""

    def __init__(self, measure, where, sentence, measured, expected=None, caveat=None):
        self.measure, self.where, self.sentence = measure, where, sentence
        self.measured, self.expected, self.caveat = measured, expected, caveat

    def json(self):
        return {"measure": self.measure, "where": self.where, "sentence": self.sentence,
                "value": jsonable(self.measured), "expected": jsonable(self.expected),
                "caveat": self.caveat}


def where_text(study, keys, values, solver=None):
    """'Ma=0.1, Re=inf, N=64' for the keys that mean something for the solver."""
    mine = study.relevant(keys, solver) if solver else keys
    return ", ".join(f"{KEY_SHORT.get(k, k)}={fmt_re(v) if k == 'reynolds' else fmt(v)}"
                     for k, v in zip(keys, values) if k in mine)


def noise_pair_values(c, w):
    """(classic noise, wc noise, source, the written times' ratio) of a classic/wc pair: from
    the per-step histories where both runs have one, else from the written times."""
    (hc, _), (hw, _) = c.noise_history, w.noise_history
    (sc, _), (sw, _) = c.noise_writes, w.noise_writes
    sampled = sw / sc if finite(sc) and finite(sw) and sc > 0 else None
    if finite(hc) and finite(hw):
        return hc, hw, "history", sampled
    return sc, sw, "writes", sampled


def noise_rows(study):
    """(others, rows): the varied keys besides the initial state, and per classic/wc pair of ok
    runs (solver, {key: value}, classic noise, wc noise, ratio, source, written-times ratio)."""
    others, groups = noise_groups(study)
    rows = []
    for key, runs in groups:
        solver, values = key[0], dict(zip(others, key[1:]))
        c = next((r for r in runs if r.p("initialState") == "classic" and r.ok), None)
        w = next((r for r in runs if r.p("initialState") == "wc" and r.ok), None)
        if not (c and w):
            continue
        nc, nw, source, sampled = noise_pair_values(c, w)
        if not (finite(nc) and finite(nw) and nc > 0):
            continue
        rows.append((solver, values, nc, nw, nw / nc, source, sampled))
    return others, rows


def noise_findings(study):
    """One finding per solver and values of the other varied keys, its resolutions in one
    sentence (coarsest first); its value is the ratio at the finest, the headline."""
    others, rows = noise_rows(study)
    rest = [k for k in others if k != "cells"]
    found = []
    for key, grp in group_by(rows, lambda r: (r[0],) + tuple(r[1].get(k) for k in rest)):
        solver, values = key[0], dict(zip(rest, key[1:]))
        grp.sort(key=lambda r: num(r[1].get("cells")))
        ma, re = values.get("mach"), values.get("reynolds")
        flow = "inviscid" if re is None else f"Re {fmt(re)}"
        at = f"At Mach {fmt(ma)}, {flow}"
        extra_keys = [k for k in rest if k not in ("mach", "reynolds")]
        extra = where_text(study, extra_keys, [values[k] for k in extra_keys], solver)
        if extra:
            at += f" ({extra})"
        def on(r):
            n = r[1].get("cells")
            return f" on {cells_text(n)}" if finite(n) else ""
        each = []
        for r in grp:
            nc, nw, ratio = r[2], r[3], r[4]
            each.append(f"{g4(1 / ratio)}x{on(r)} ({g4(nc)} to {g4(nw)})" if ratio < 1 else
                        f"not at all{on(r)} ({g4(nc)} classic, {g4(nw)} wc)")
        cuts = any(r[4] < 1 for r in grp)
        verb = (f"the weakly-compressible start cuts {solver}'s centre-pressure noise "
                if cuts else f"the weakly-compressible start does not cut {solver}'s "
                "centre-pressure noise: ")
        ratios = " and ".join(f"{g4(r[4])}{on(r)}" if len(grp) > 1 else g4(r[4]) for r in grp)
        sources = {r[5] for r in grp}
        if sources == {"history"}:
            sampled = [r[6] for r in grp if r[6] is not None]
            how = "from the centre pressure at every time step" + (
                f" (the written times alone give {' and '.join(g4(q) for q in sampled)})"
                if sampled else "")
        elif sources == {"writes"}:
            how = "from the written times alone (no per-step history)"
        else:
            how = "from the per-step histories where both runs have one, else the written times"
        sentence = f"{at}, {verb}{' and '.join(each)}: ratio wc/classic {ratios} {how}"
        expected = ma if finite(ma) else None
        if expected is not None:
            sentence += (f"; the benchmark predicts about Ma = {g4(ma)} (classic O(Ma), "
                         "wc O(Ma²) or better).")
        else:
            sentence += "."
        notes = []
        coarse = [r for r in grp if r[4] > TOO_COARSE]
        if coarse:
            names = " and ".join(cells_text(r[1].get("cells")) if finite(r[1].get("cells"))
                                 else "this resolution" for r in coarse)
            notes.append(f"{names} {'is' if len(coarse) == 1 else 'are'} too coarse to show the "
                         "headline: the wc start's noise is nearly the classic start's, both "
                         "set by the discretisation error rather than by the initial state"
                         + ("" if len(coarse) < len(grp) else
                            "; refine the mesh to see the ratio fall"))
        finest = grp[-1]
        if expected is not None and TOO_COARSE >= finest[4] > 1.5 * expected:
            notes.append("the ratio is above Ma because the wc start's remaining noise is "
                         "mostly discretisation error, which falls as the mesh is refined")
        caveat = "; ".join(notes)
        caveat = caveat[0].upper() + caveat[1:] + "." if caveat else None
        where = where_text(study, rest, [values[k] for k in rest], solver)
        found.append(Finding("noise ratio", f"{solver}" + (f", {where}" if where else ""),
                             sentence, finest[4], expected, caveat))
    return found


def spectrum_findings(study):
    """Where the classic start's centre error rings loudest, against the predicted modes: one
    finding per solver and values of the other varied keys, its Mach numbers in one sentence."""
    if "centreSpectrum" not in study.figures:
        return []
    runs = [r for r in study.runs if r.ok and r.p("initialState") == "classic" and
            r.spectrum is not None and r.spectrum["peaks"]]
    # Mach numbers and resolutions in one sentence: the rest of the varied keys make groups.
    rest = [k for k in study.vary if k not in ("mach", "initialState", "cells")]
    found = []
    for key, grp in group_by(runs, lambda r: (r.solver,) + tuple(
            r.p(k) if k in study.relevant(rest, r.solver) else None for k in rest)):
        grp.sort(key=lambda r: (num(r.p("mach")), num(r.p("cells"))))
        several = len(distinct([r.p("cells") for r in grp])) > 1

        def on(r, several=several):
            return f" on {cells_text(r.p('cells'))}" if several else ""
        tops, modes = [], []
        for r in grp:
            top = max(r.spectrum["peaks"], key=lambda p: num(p["amplitude"]))
            tops.append(top)
            modes.append(nearest_mode(top["frequency"], r.spectrum["acousticModes"]))
        if any(m is None for m in modes):
            continue
        where = where_text(study, rest, list(key[1:]), key[0])
        each = "; ".join(
            f"at Mach {fmt(r.p('mach'))}{on(r)} f = {g4(t['frequency'])} against |k|/2π = "
            f"{mode_label(m['k'])}'s {g4(m['frequency'])} "
            f"({pct(t['frequency'] / m['frequency'] - 1)})"
            for r, t, m in zip(grp, tops, modes))
        sentence = (f"The strongest peak of {key[0]}'s classic-start centre error"
                    f"{f' ({where})' if where else ''} and the predicted acoustic mode nearest "
                    f"it (f = c0 |k|/2π): {each}.")
        silent = sorted({mode_label(m["k"]) for m in modes if m.get("atCentre") is False})
        caveat = (f"The standing-wave pattern of |k|/2π = {', '.join(silent)} is zero at the "
                  "centre: the centre hears that wave through the vortex's advection of it "
                  "(src/metrics/centre_spectrum.hpp)." if silent else None)
        found.append(Finding("loudest mode", f"{key[0]}, classic" + (f", {where}" if where else ""),
                             sentence, [t["frequency"] for t in tops],
                             [m["frequency"] for m in modes], caveat))
    return found


def order_findings(study):
    orders = [o for o in study.orders if finite(o.get("order"))]
    found = []
    if len(orders) > MAX_ORDER_FINDINGS:
        # A long list would bury the headline: the velocity orders, the rest in the table.
        norm = "U_L2" if any(o.get("norm") == "U_L2" for o in orders) else orders[0].get("norm")
        orders = [o for o in orders if o.get("norm") == norm]
    for o in orders:
        solver, norm, order = o.get("solver"), o.get("norm"), o["order"]
        cells = o.get("cells") or []
        errors = o.get("errors") or []
        fixed = o.get("fixed") or {}
        label = order_label(study, o)
        span = ", ".join(fmt(c) for c in cells)
        sentence = (f"{solver}'s {norm} converges at observed order {g4(order)} over N = {span}"
                    + (f" ({label})" if label else "")) if order > 0 else (
            f"{solver}'s {norm} does not converge over N = {span}"
            + (f" ({label})" if label else "") + f": observed order {g4(order)}")
        expected = EXPECTED_ORDER.get(solver)
        sentence += (f"; a second-order scheme expects {g4(expected)}." if expected else ".")
        notes = []
        if order < 0 and len(errors) >= 2:
            notes.append(f"A negative order means the error grew under refinement "
                         f"({g4(errors[0])} at N = {fmt(cells[0])} to {g4(errors[-1])} at "
                         f"N = {fmt(cells[-1])})")
            if fixed.get("initialState") == "classic" or study_const(study, "initialState") == "classic":
                notes.append("with the classic start the error at the latest time is the "
                             "acoustic noise that start injects, O(Ma) on every mesh and damped "
                             "less on a finer one, not the discretisation error: read the wc "
                             "start's order")
            else:
                notes.append("the error at this time is not the discretisation error")
        ma = fixed.get("mach", study_const(study, "mach"))
        re = fixed.get("reynolds", study_const(study, "reynolds"))
        if finite(ma) and finite(re) and errors and finite(errors[-1]) and norm and \
                norm.startswith(("U_", "p_", "pMeanFree_", "omega_")):
            floor = ma * ma / re
            if abs(errors[-1]) < 5 * floor and (expected is None or order < expected - 0.5):
                notes.append(f"the finest error ({g4(errors[-1])}) is at the viscous floor, the "
                             f"analytic solution's own O(Ma²/Re) model error (Ma²/Re = "
                             f"{g4(floor)} here, docs/solution.md): it hides the solver's order")
        if len(cells) == 2:
            notes.append("from two resolutions: a slope between them, not a fit")
        caveat = "; ".join(notes)
        caveat = caveat[0].upper() + caveat[1:] + "." if caveat else None
        found.append(Finding("observed order", f"{solver}, {norm}" + (f", {label}" if label else ""),
                             sentence, order, expected, caveat))
    return found


def ke_findings(study):
    found = []
    for (solver, re), runs in group_by([r for r in study.runs if r.ok],
                                        lambda r: (r.solver, r.p("reynolds"))):
        got = [(r, *ke_change(r)) for r in runs]
        got = [g for g in got if g[1] is not None]
        if not got:
            continue
        dev = [(g[1] - (g[2] or 0.0), g) for g in got]
        worst = max(dev, key=lambda d: abs(d[0]))[1]
        lo, hi = min(g[1] for g in got), max(g[1] for g in got)
        t_end = worst[0].series["time"][-1]
        exact = worst[2]
        flow = "inviscid" if re is None else f"Re {fmt(re)}"
        span = pct(lo) if len(got) == 1 or math.isclose(lo, hi) else f"{pct(lo)} to {pct(hi)}"
        sentence = (f"{solver}'s kinetic energy ({flow}) changes by {span} from its own t = 0 "
                    f"value to t = {fmt(float(t_end))} over its {len(got)} run(s)"
                    + (f"; the exact change is {pct(exact)}" if exact is not None else "")
                    + f"; the largest departure is {study.label(worst[0], solver=False)}.")
        caveat = None
        r0 = worst[0]
        if r0.has_series("ke_exact"):
            d0 = float(r0.series["ke"][0] / r0.series["ke_exact"][0] - 1)
            if abs(d0) > 1e-4:
                caveat = (f"At t = 0 the discrete energy is already {pct(d0)} off F²/4 "
                          "(the cells or particles hold averages or samples of the field, not "
                          "its exact integral): changes are measured from that value, not read "
                          "as a loss.")
        found.append(Finding("ke change", f"{solver}, Re={fmt_re(re)}", sentence,
                             worst[1], exact, caveat))
    return found


def stability_findings(study):
    found = []
    for solver in study.solvers():
        rs = [r for r in study.runs if r.solver == solver]
        cls = {k: [r for r in rs if classify(r) == k]
               for k in ("accurate", "degraded", "blown up", "not run")}
        parts = [f"{len(v)} {k}" for k, v in cls.items() if v]
        sentence = f"Of {solver}'s {len(rs)} runs: " + ", ".join(parts)
        bits = []
        if cls["blown up"]:
            first = min(cls["blown up"], key=lambda r: num(r.failed_at)
                        if finite(r.failed_at) else math.inf)
            bits.append(f"the first blow-up at t = {fmt(first.failed_at)} "
                        f"({study.label(first, solver=False)})")
        if cls["degraded"]:
            worst = max(cls["degraded"], key=lambda r: abs((ke_change(r)[0] or 0.0)))
            ch = ke_change(worst)[0]
            bits.append(f"the worst degraded run ({study.label(worst, solver=False)}) changed its "
                        f"kinetic energy by {pct(ch)} with U_L2rel {g4(worst.last('U_L2rel'))}")
        sentence += ("; " + "; ".join(bits) if bits else "") + "."
        found.append(Finding("stability", f"{solver}: accurate runs of {len(rs)}", sentence,
                             len(cls["accurate"]), None, None))
    return found


def work_precision_findings(study):
    if "workPrecision" not in study.figures:
        return []
    pts = work_points(study)
    if not pts:
        return []
    text = work_precision_winner(study, pts)
    stops = convergence_stops(study, pts)
    if stops:
        text += "; " + "; ".join(stops)
    return [Finding("work-precision", "U_L2 against wall time",
                    f"Work against precision (U_L2 at the latest time against wall time): {text}.",
                    None, None, "Wall times are of this machine and its load; errors are not.")]


# The findings, one generator per measure: a new measure (e.g. errors against a reference
# solution) is one more line here and its definition below.
FINDINGS = [noise_findings, spectrum_findings, order_findings, ke_findings, stability_findings,
            work_precision_findings]
DEFINITIONS = {
    "noise": "acoustic noise: the time-RMS over [0, T] of the centre-pressure error "
             "(p_c - p_c,exact) / (F²/2), p_c the pressure at the domain's centre (0.5, 0.5) and "
             "F²/2 the leading-order exact centre pressure, from the run's centre pressure at "
             "every time step (centre.csv, trapezoidal; summary.json: acousticNoise).",
    "written-times noise": "the same RMS over the written times alone (acousticNoiseSampled), "
                           "the measure of a run without a per-step history: at Mach 0.1 the "
                           "loudest mode rings with period Ma/2 = 0.05, and writes every 0.02 "
                           "sample it below its Nyquist rate.",
    "loudest mode": "the frequency of the strongest peak of a run's centre-error spectrum and "
                    "the predicted acoustic mode nearest it (see acoustic modes), with their "
                    "relative offset: the mesh's or particles' dispersion lowers it.",
    "acoustic modes": "the wavevectors k of the classic start's O(Ma) pressure error (2π (2,0), "
                      "(2,2), (1,3), (4,0), (2,4)), each ringing at f = c0 |k| / 2π with "
                      "c0 = 1/Ma; the spectrum is the amplitude spectrum of the centre error over "
                      "F²/2 from the per-step history (summary.json: centreSpectrum).",
    "mean-free noise": "the same with each field's domain mean removed before the centre value "
                       "is compared (acousticNoiseMeanFree): a drifting mean pressure is a mass "
                       "or volume error, not sound.",
    "noise ratio": "noise of the weakly-compressible (wc) start over that of the classic start, "
                   "same solver and parameters otherwise. The benchmark expects about Ma: the "
                   "classic start injects O(Ma) noise, the wc start O(Ma²) or less "
                   "(docs/solution.md).",
    "observed order": "the least-squares slope of log(error) against log(h), h = 1/cells, at "
                      "the latest time: 2 means the error falls 4x when h halves.",
    "ke change": "(ke(t) - ke(0)) / ke(0): the kinetic energy per unit mass sum(rho u²/2 V) / "
                 "sum(rho V) relative to the run's own value at t = 0; exact: F(t)² - 1 = "
                 "exp(-16 π² t / Re) - 1, zero inviscid.",
    "stability": f"blown up: the run stopped (NaN/Inf, or a density outside its band); degraded: "
                 f"it finished but its kinetic-energy change departs from the exact one by more "
                 f"than {KE_DEGRADED:.0%} or its U_L2rel exceeds {U_DEGRADED:.0%} at the latest "
                 "time; accurate: neither.",
    "work-precision": "which solver reaches a given U_L2 in less wall time, at the smallest "
                      "error every solver reaches, each solver's time interpolated linearly in "
                      "log(time) against log(U_L2) between its two runs either side of that "
                      "error; a solver stops converging where a finer run's U_L2 is not below "
                      "the coarser one's.",
    "U_L2rel": "the L2 velocity error divided by the L2 norm of the exact velocity.",
    "viscous floor": "in a viscous run the analytic solution itself is exact only to "
                     "O(Ma²/Re) (docs/solution.md, Validity): errors cannot converge below it.",
}
# The figures' own measures, defined when the figure is shown.
FIGURE_MEASURES = {"centrePressure": ["noise", "written-times noise", "mean-free noise",
                                      "noise ratio"],
                   "centreSpectrum": ["acoustic modes"],
                   "ke": ["ke change"], "convergence": ["observed order"],
                   "workPrecision": ["work-precision"], "stability": ["stability", "U_L2rel"],
                   "contours": []}


def key_findings(study, sections):
    found = []
    for make in FINDINGS:
        found += make(study)
    return found


def definitions(study, findings, sections):
    """(term, text) for every measure the findings and the figures show, norms included."""
    terms = []
    for f in findings:
        if f.measure not in terms:
            terms.append(f.measure)
        if f.caveat and "viscous floor" in f.caveat and "viscous floor" not in terms:
            terms.append("viscous floor")
    for sec in sections:
        for t in FIGURE_MEASURES.get(sec.name, []):
            if t not in terms:
                terms.append(t)
    out = [(t, DEFINITIONS[t]) for t in terms if t in DEFINITIONS]
    if "convergence" in study.figures or any(f.measure == "observed order" for f in findings):
        out += [(n["name"], n.get("meaning") or "") for n in study.order_norms]
    return out


NO_FINDINGS = "No findings: the study has no runs to report on."


def findings_table(findings):
    t = Table(["measure", "where", "measured", "expected"])
    for f in findings:
        t.add(f.measure, f.where, f.measured, f.expected)
    return t
