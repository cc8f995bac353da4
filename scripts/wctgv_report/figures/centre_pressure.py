"""Figure "centrePressure": the benchmark's figure, the centre-pressure relative error of the
classic and wc starts against time (from each run's per-step history where it has one), and the
table of their acoustic noise, from the history and from the written times side by side."""
import math

from ..formatting import DL, KEY_SHORT, Table, fmt, fmt_re
from ..measures import centre_error_curve, noise_groups, points_per_period
from ..plotting import INIT_COLOUR, legend, plt, save_figure, shade, tight_layout
from ..values import distinct, finite, num, same_value


def noise_pair(runs):
    """The ok classic and wc runs of a noise group (either None where it has none)."""
    def pick(init):
        return next((r for r in runs if r.p("initialState") == init and r.ok), None)
    return pick("classic"), pick("wc")


def source_text(c, w):
    """Where a pair's noise comes from: "history", "writes", or each start's where they differ."""
    def of(r):
        return None if r is None else ("history" if r.noise_history[0] is not None else "writes")
    a, b = of(c), of(w)
    if a == b or b is None:
        return a
    if a is None:
        return b
    return f"classic {a}, wc {b}"


def ratio(a, b):
    return a / b if finite(a) and finite(b) and b != 0 else None


def noise_table(study):
    """The acoustic noise of classic against wc, per solver and the other parameters: from the
    per-step history (where a run has one) beside the written times' RMS, with the wc/classic
    ratio of each (the findings' sentences: noise_findings)."""
    others, groups = noise_groups(study)
    table = Table(["solver"] + [KEY_SHORT.get(k, k) for k in others] + [
        "noise from", "noise classic", "noise wc", "ratio wc/classic",
        "written-times noise classic", "written-times noise wc", "written-times ratio",
        "mean-free ratio", "written-times mean-free ratio", "points per period"],
        none_as={"Re": "inf"})
    for key, runs in groups:
        c, w = noise_pair(runs)
        if c is None and w is None:
            continue
        (hc, hmc), (hw, hmw) = [(r.noise_history if r else (None, None)) for r in (c, w)]
        (sc, smc), (sw, smw) = [(r.noise_writes if r else (None, None)) for r in (c, w)]
        dense = [points_per_period(r, centre_error_curve(r)[0]) for r in (c, w)
                 if r is not None and centre_error_curve(r) is not None]
        dense = [d for d in dense if d is not None]
        table.add(key[0], *key[1:], source_text(c, w), hc, hw, ratio(hw, hc), sc, sw,
                  ratio(sw, sc), ratio(hmw, hmc), ratio(smw, smc), min(dense) if dense else None)
    return table


def curves(study):
    """(run, t, error, source) of every ok run with a centre-pressure curve: what the figure
    draws."""
    out = []
    for r in study.runs:
        got = centre_error_curve(r) if r.ok else None
        if got is not None:
            out.append((r,) + got)
    return out


def fig_centre_pressure(study, sec):
    sec.table = noise_table(study)
    drawn = curves(study)
    if not drawn:
        sec.note = "No ok run with a centre-pressure time series: figure skipped."
        return
    runs = [d[0] for d in drawn]
    machs = distinct([r.p("mach") for r in runs])
    res = distinct([r.p("reynolds") for r in runs])
    # A row per solver (and Reynolds number), each with its own y scale: one solver's larger
    # errors must not flatten the other's classic/wc curves, which are the headline.
    rows = [(s, re) for s in study.solvers(runs) for re in res
            if any(r.solver == s and same_value(r.p("reynolds"), re) for r in runs)]
    size = (max(7.5, 5.0 * len(machs) + 1), 3.4 * len(rows) + 0.6)
    fig, axes = plt.subplots(len(rows), len(machs), figsize=size, squeeze=False, sharex=True)
    rest = [k for k in study.vary if k not in ("mach", "reynolds", "initialState")]
    for i, (solver, re) in enumerate(rows):
        for j, ma in enumerate(machs):
            ax = axes[i][j]
            here = [d for d in drawn if d[0].solver == solver and same_value(d[0].p("mach"), ma)
                    and same_value(d[0].p("reynolds"), re)]
            # Several runs of one initial state in a panel (e.g. cells varied): shades of it,
            # the finest darkest.
            here.sort(key=lambda d: -num(d[0].p("cells")) if finite(d[0].p("cells")) else 0)
            seen = {}
            for r, t, e, source in here:
                init = r.p("initialState")
                n = sum(1 for q in here if q[0].p("initialState") == init)
                k = seen.setdefault(init, 0)
                seen[init] += 1
                c = shade(INIT_COLOUR.get(init, "tab:gray"), k, n)
                label = study.label(r, ["initialState"] + rest, solver=False)
                # Thin lines, so that the ringing stays readable; the finest runs on top, and
                # at each resolution the wc curve over the classic one it is compared with.
                # Written times alone are samples, not a curve: their points are marked.
                ax.plot(t, e, color=c, lw=0.8 if source == "history" else 1.0,
                        marker=None if source == "history" else "o", ms=2.5,
                        zorder=20 - 2 * k + (1 if init == "wc" else 0),
                        label=label + ("" if source == "history" else " (written times)"))
            ax.axhline(0, color="k", lw=0.5, zorder=1)
            ax.set_title(f"{solver}: Ma={fmt(ma)}, Re={fmt_re(re)}", fontsize=10)
            ax.grid(True, alpha=0.3)
            if i == len(rows) - 1:
                ax.set_xlabel(f"time t {DL}")
            if j == 0:
                ax.set_ylabel("(p_c - p_c,exact) / p_c,exact")
            if here:
                legend(ax, loc="upper right")
    fig.suptitle("Centre-pressure error: classic start (blue) vs wc start (red, on top); "
                 "each row its own scale")
    tight_layout(fig)
    save_figure(fig, study, sec)
    sec.note = curves_note(drawn)


def curves_note(drawn):
    """What the curves are made of: the histories' density, and the runs drawn from the written
    times alone."""
    dense = [(points_per_period(r, t), r) for r, t, e, source in drawn if source == "history"]
    dense = [(d, r) for d, r in dense if d is not None]
    sparse = [r for r, t, e, source in drawn if source == "writes"]
    parts = []
    if dense:
        d, r = min(dense, key=lambda x: x[0])
        parts.append(f"Curves from each run's centre pressure at every time step (centre.csv): "
                     f"at least {math.floor(d + 1e-9)} points per acoustic period Ma/2 "
                     f"(fewest: {r.solver}, {r.case}).")
    if sparse:
        names = sorted({r.solver for r in sparse})
        parts.append(f"{', '.join(names)}: no per-step history, drawn from the written times "
                     "alone (marked points), which sample the ringing below its Nyquist rate "
                     "where writes are further apart than Ma/4.")
    return " ".join(parts)
