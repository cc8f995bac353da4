"""Figure "workPrecision": U_L2 at the latest time against wall time."""
from ..formatting import DL, Table, fmt
from ..measures import stops_converging, work_curves, work_points
from ..plotting import colours, legend, plt, save_figure, solver_styles


def fig_work_precision(study, sec):
    rest = [k for k in study.vary if k != "cells"]
    runs = [r for r in study.runs if r.ok]
    sec.table = Table(["solver", "variant", "cells", "wall_s", "cpu_s", "U_L2"])
    for r in runs:
        sec.table.add(r.solver, study.label(r, rest, solver=False, fallback=False) or "—",
                      r.p("cells"), r.wall_s, r.cpu_s, r.last("U_L2"))
    pts = work_points(study)
    if not pts:
        sec.note = "No ok run with both a wall time and a velocity error: figure skipped."
        return
    groups = work_curves(study, pts)
    styles = solver_styles(study.solvers())
    fig, ax = plt.subplots(figsize=(8, 5.2))
    stopped = False
    for (key, grp), c in zip(groups, colours(len(groups))):
        x = [r.wall_s for r in grp]
        y = [r.last("U_L2") for r in grp]
        lab = study.label(grp[0], rest)
        style = styles[key[0]]
        ax.loglog(x, y, marker=style.marker, color=c, ms=6, ls=style.linestyle, lw=1.3, label=lab)
        for r, xi, yi in zip(grp, x, y):
            ax.annotate(f"{fmt(r.p('cells'))}", (xi, yi), textcoords="offset points",
                        xytext=(5, 4), fontsize=7.5, color=c)
        i = stops_converging(grp)
        if i is not None:
            # The refinement that bought no accuracy: ringed, with the segment leading to it.
            ax.loglog(x[i], y[i], "o", ms=14, mfc="none", mec="red", mew=1.6)
            ax.annotate("stops converging", (x[i], y[i]), textcoords="offset points",
                        xytext=(8, -14), fontsize=7.5, color="red")
            stopped = True
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel(f"U_L2 at the latest time {DL}")
    ax.set_title("Work-precision (labels: cells per side)")
    ax.grid(True, which="both", alpha=0.3)
    if stopped:
        ax.plot([], [], ls="none", marker="o", ms=10, mfc="none", mec="red", mew=1.6,
                label="stops converging: finer, no smaller error")
    legend(ax, loc="best")
    save_figure(fig, study, sec)
