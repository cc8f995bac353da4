"""The report's opening and its gate: "At a glance", one row per solver with the benchmark's four
answers (the headline noise ratio at the finest resolution, the wc start's order of U_L2, the
kinetic-energy change, the stability count) each beside its expectation; and "Checks", every
expectation of the study as `wctgv report` checked it (data/checks.json)."""
from .findings import noise_rows, where_text
from .formatting import Table, cells_text, g4, pct
from .measures import classify, ke_change, study_const
from .values import distinct, finite, num

GLANCE_COLUMNS = ["solver", "noise ratio wc/classic (finest N)", "expected",
                  "observed order U_L2 (wc start)", "expected", "ke change (largest)",
                  "expected", "stability", "expected"]


def display_name(study, solver):
    """The solver's name with the SPH's scheme where the name lacks it: runs named "sph" (a study
    from before the runner named its scheme) all of one sph.motion say "sph (eulerian)"."""
    if solver != "sph":
        return solver
    motions = distinct([r.p("sph.motion") for r in study.runs if r.solver == solver])
    return f"sph ({motions[0]})" if len(motions) == 1 and isinstance(motions[0], str) else solver


# Measures the table shows as percentages: their bounds are shown so too.
PERCENT = {"keChange", "accurateRuns"}


def bound_text(c):
    """'≤ 0.35', '≥ 1.8', '|change| ≤ 1%': a check's bound in the table's units."""
    def v(x):
        return f"{100 * x:.4g}%" if c["measure"] in PERCENT else g4(x)
    parts = []
    if c.get("min") is not None:
        parts.append(f"≥ {v(c['min'])}")
    if c.get("max") is not None:
        parts.append(f"≤ {v(c['max'])}")
    if c.get("maxAbs") is not None:
        parts.append(f"|·| ≤ {v(c['maxAbs'])}")
    return ", ".join(parts) or c["bound"]


def expectation(study, solver, measure, norm=None):
    """'≤ 0.35: pass' for each check of `measure` that measured `solver`; None where none did."""
    got = []
    for c in study.checks or []:
        if c["measure"] != measure or (norm and c.get("norm") != norm):
            continue
        mine = [g for g in c["groups"] if g["solver"] == solver]
        if mine:
            got.append(f"{bound_text(c)}: {'pass' if all(g['passed'] for g in mine) else 'FAIL'}")
    return "; ".join(got) if got else None


def headline(study, rows, solver):
    """The noise ratio of the solver's classic/wc pair at its finest resolution (the worst one
    where several pairs share it) as text, or None."""
    mine = [r for r in rows if r[0] == solver]
    if not mine:
        return None
    cells = lambda r: num(r[1].get("cells", study_const(study, "cells")))  # noqa: E731
    finest = max(cells(r) for r in mine)
    at = [r for r in mine if cells(r) == finest or not finite(finest)]
    if len(at) == 1:
        return f"{g4(at[0][4])} on {cells_text(finest)}"
    # Several pairs at the finest resolution (a Mach number varied): each, named by what differs.
    keys = [k for k in at[0][1] if k != "cells" and len(distinct([r[1].get(k) for r in at])) > 1]
    each = ", ".join(f"{g4(r[4])} ({where_text(study, keys, [r[1].get(k) for k in keys], solver)})"
                     for r in at)
    return f"{each} on {cells_text(finest)}"


def wc_order(study, solver):
    init = study_const(study, "initialState")
    got = [o["order"] for o in study.orders
           if o.get("solver") == solver and o.get("norm") == "U_L2" and finite(o.get("order"))
           and (o.get("fixed") or {}).get("initialState", init) == "wc"]
    if not got:
        return None
    return g4(min(got)) + (f" (lowest of {len(got)})" if len(got) > 1 else "")


def largest_ke_change(study, solver):
    got = [ke_change(r) for r in study.runs if r.solver == solver and r.ok]
    got = [g for g in got if g[0] is not None]
    if not got:
        return None
    change, exact = max(got, key=lambda g: abs(g[0] - (g[1] or 0.0)))
    return pct(change) + (f" (exact {pct(exact)})" if exact else "")


def stability(study, solver):
    rs = [r for r in study.runs if r.solver == solver]
    accurate = sum(classify(r) == "accurate" for r in rs)
    return f"{accurate} of {len(rs)} accurate"


def glance_table(study):
    _, rows = noise_rows(study)
    t = Table(GLANCE_COLUMNS)
    for s in study.solvers():
        t.add(display_name(study, s), headline(study, rows, s),
              expectation(study, s, "noiseRatio"), wc_order(study, s),
              expectation(study, s, "order", "U_L2"), largest_ke_change(study, s),
              expectation(study, s, "keChange"), stability(study, s),
              expectation(study, s, "accurateRuns"))
    return t


def checks_line(study):
    """One sentence on the checks: how many pass, which fail."""
    if study.checks is None:
        return "The study's expectations were not checked (scripts/report.py run alone)."
    if not study.checks:
        return ("The study has no expectations (an `expect` block in its spec, or "
                "`wctgv report --expect FILE`, makes this report a check).")
    failed = [c["name"] for c in study.checks if not c["passed"]]
    n = len(study.checks)
    if not failed:
        return f"All {n} of the study's checks pass."
    return f"{n - len(failed)} of {n} checks pass; failed: {', '.join(failed)}."


def checks_table(study):
    t = Table(["check", "measure", "selects", "bound", "result", "measured"])
    for c in study.checks or []:
        where = ", ".join(f"{k} {v}" for k, v in c["where"].items()) or "every run"
        t.add(c["name"], c["measure"] + (f" {c['norm']}" if c.get("norm") else ""), where,
              c["bound"], "pass" if c["passed"] else "FAIL", c["message"])
    return t
