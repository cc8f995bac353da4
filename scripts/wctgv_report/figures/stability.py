"""Figure "stability": the map of accurate, degraded and blown-up runs and the errors' growth."""
import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Rectangle

from ..formatting import DL, KEY_SHORT, Table, fmt, fmt_re, g4, pct
from ..measures import KE_DEGRADED, U_DEGRADED, classify, ke_change, running_noise
from ..plotting import CLASS_COLOUR, colours, legend, plt, save_figure, tight_layout
from ..values import distinct, finite, same_value


def fig_stability(study, sec):
    shown = list(study.vary)
    sec.table = Table(["case", "solver"] + [KEY_SHORT.get(k, k) for k in shown] + [
        "status", "class", "failedAt", "ke change", "U_L2rel", "acousticNoise", "message"],
        none_as={"Re": "inf"})
    for r in study.runs:
        # A failed run's latest values are those just before the blow-up: worth showing.
        sec.table.add(r.case, r.solver, *[r.p(k) for k in shown], r.status, classify(r),
                      r.failed_at, ke_change(r)[0], r.last("U_L2rel"), r.noise,
                      r.message or None)
    if not study.runs:
        sec.note = "The study has no runs: figure skipped."
        return
    solvers = study.solvers()
    keys = {s: map_keys(study, s) for s in solvers}
    ncol = len(solvers)
    strip = all(len(k) < 2 for k in keys.values())  # a 1D strip needs less height
    fig, axes = plt.subplots(3, ncol, figsize=(max(5.2 * ncol, 7), 10.5 if strip else 12),
                             squeeze=False,
                             gridspec_kw={"height_ratios": [0.55 if strip else 1.15, 1, 1]})
    for j, solver in enumerate(solvers):
        stability_map(study, axes[0][j], solver, keys[solver])
        stability_growth(study, axes[1][j], axes[2][j], solver, keys[solver])
    fig.suptitle("Stability map (top): green accurate, amber degraded (kinetic-energy change off "
                 f"the exact one by > {KE_DEGRADED:.0%}, or U_L2rel > {U_DEGRADED:.0%}),\n"
                 "red blew up, grey not run; error growth over time (below)", fontsize=11)
    tight_layout(fig)
    save_figure(fig, study, sec)


def map_keys(study, solver):
    """The map's axes: the first two varied keys other than cells that matter to the solver."""
    keys = [k for k in study.relevant(study.vary, solver) if k != "cells"][:2]
    if not keys and "cells" in study.vary:
        keys = ["cells"]
    return keys


def stability_map(study, ax, solver, keys):
    runs = [r for r in study.runs if r.solver == solver]
    xk = keys[0] if keys else None
    yk = keys[1] if len(keys) > 1 else None
    xs = distinct([r.p(xk) for r in runs]) if xk else [None]
    ys = distinct([r.p(yk) for r in runs]) if yk else [None]
    extra = [k for k in study.relevant(study.vary, solver) if k not in keys]
    for i, xv in enumerate(xs):
        for j, yv in enumerate(ys):
            here = [r for r in runs if (xk is None or same_value(r.p(xk), xv)) and
                    (yk is None or same_value(r.p(yk), yv))]
            if not here:
                continue
            classes = [classify(r) for r in here]
            face = next((CLASS_COLOUR[c] for c in ("blown up", "degraded", "accurate")
                         if c in classes), CLASS_COLOUR["not run"])
            ax.add_patch(Rectangle((i - 0.5, j - 0.5), 1, 1, facecolor=face, edgecolor="white",
                                   lw=2))
            lines = []
            for r, c in zip(here, classes):
                if c == "blown up":
                    word = (f"blow-up at t={fmt(r.failed_at)}" if finite(r.failed_at)
                            else "failed")
                elif c == "degraded":
                    ch, ex = ke_change(r)
                    word = (f"degraded: ke {pct(ch - (ex or 0.0))}" if ch is not None
                            else "degraded")
                    if ch is not None and abs(ch - (ex or 0.0)) <= KE_DEGRADED:
                        word = f"degraded: U_L2rel {g4(r.last('U_L2rel'))}"
                else:
                    word = c
                pre = study.label(r, extra, solver=False) + ": " if len(here) > 1 else ""
                if pre + word not in lines:  # runs the solver does not tell apart
                    lines.append(pre + word)
            ax.text(i, j, "\n".join(lines), ha="center", va="center",
                    fontsize=fit_font(ax, lines, len(xs), len(ys)))
    ax.set_xlim(-0.5, len(xs) - 0.5)
    ax.set_ylim(-0.5, len(ys) - 0.5)
    ax.set_xticks(range(len(xs)))
    ax.set_xticklabels([fmt_re(v) if xk == "reynolds" else fmt(v) for v in xs])
    ax.set_yticks(range(len(ys)))
    ax.set_yticklabels([fmt_re(v) if yk == "reynolds" else fmt(v) for v in ys] if yk else [""])
    ax.set_xlabel(xk or "(no varied parameter)")
    ax.set_ylabel(yk or "")
    ax.set_title(solver, fontsize=10)


def fit_font(ax, lines, nx, ny):
    """A font size at which the lines fit in one map cell (about 0.6 em a character)."""
    w, h = ax.get_position().width * ax.figure.get_figwidth(), \
        ax.get_position().height * ax.figure.get_figheight()
    by_width = 0.9 * w / nx * 72 / (0.6 * max(len(x) for x in lines))
    by_height = 0.9 * h / ny * 72 / (1.3 * len(lines))
    return max(4.5, min(9.0, by_width, by_height))


def stability_growth(study, ax_ke, ax_noise, solver, keys):
    runs = [r for r in study.runs if r.solver == solver and r.status in ("ok", "failed")
            and r.has_series("ke_relerr")]
    # Failed runs are drawn too, thin and dashed up to their blow-up: their growth is the point.
    drew = {id(ax_ke): False, id(ax_noise): False}
    # Too many runs for one colour and legend line each: colour by the map's first key.
    by_key = keys[0] if len(runs) > 8 and keys else None
    if by_key:
        values = distinct([r.p(by_key) for r in runs])
        palette = colours(len(values))
        run_colours = [palette[next(i for i, v in enumerate(values) if same_value(v, r.p(by_key)))]
                       for r in runs]
    else:
        run_colours = colours(len(runs))
    for r, c in zip(runs, run_colours):
        t = r.series["time"]
        ls, lw = ("-", 1.5) if r.ok else ((0, (3, 2)), 1.1)
        lab = study.label(r, study.relevant(study.vary, solver), solver=False) + (
            "" if r.ok else " (failed)")
        if by_key:
            lab = "_nolegend_"
        ke = np.abs(r.series["ke_relerr"])
        ax_ke.semilogy(t, np.where(ke > 0, ke, np.nan), color=c, ls=ls, lw=lw, label=lab)
        drew[id(ax_ke)] = True
        if all(k in r.series for k in ("pCentre", "pCentre_exact", "ke_exact")):
            ax_noise.semilogy(t, running_noise(r), color=c, ls=ls, lw=lw, label=lab)
            drew[id(ax_noise)] = True
        if not r.ok and len(t):
            ax_ke.plot(t[-1], ke[-1], "x", color=c, ms=8)
    for ax, what in ((ax_ke, "|ke_relerr|"), (ax_noise, "running acoustic noise")):
        ax.set_xlabel(f"time t {DL}")
        ax.set_ylabel(f"{what} {DL}")
        ax.grid(True, which="both", alpha=0.3)
        if drew[id(ax)]:
            # The start of a run can be exact to round-off: keep the axis on the growth.
            lo, hi = ax.get_ylim()
            ax.set_ylim(max(lo, hi * 1e-7), hi)
        if drew[id(ax)] and by_key:
            proxies = [Line2D([], [], color=c, lw=1.5,
                              label=study.label(next(r for r in runs if same_value(
                                  r.p(by_key), v)), [by_key], solver=False))
                       for v, c in zip(values, palette)]
            proxies.append(Line2D([], [], color="0.3", ls=(0, (3, 2)), lw=1.1,
                                  label="failed (x: blow-up)"))
            ax.legend(handles=proxies, fontsize=8, loc="best", framealpha=0.85)
        elif drew[id(ax)]:
            legend(ax, loc="best")
        else:
            ax.text(0.5, 0.5, "no time series", transform=ax.transAxes, ha="center",
                    va="center", color="0.4")
    ax_ke.set_title(f"{solver}: kinetic-energy error", fontsize=10)
    ax_noise.set_title(f"{solver}: RMS of centre-pressure error up to t", fontsize=10)
