"""Figure "workPrecision": U_L2 at the latest time against wall time."""
from ..formatting import DL, Table, fmt
from ..plotting import colours, legend, plt, save_figure, solver_styles
from ..values import finite, group_by, num


def fig_work_precision(study, sec):
    rest = [k for k in study.vary if k != "cells"]
    runs = [r for r in study.runs if r.ok]
    sec.table = Table(["solver", "variant", "cells", "wall_s", "cpu_s", "U_L2"])
    for r in runs:
        sec.table.add(r.solver, study.label(r, rest, solver=False, fallback=False) or "—",
                      r.p("cells"), r.wall_s, r.cpu_s, r.last("U_L2"))
    pts = [r for r in runs if finite(r.wall_s) and r.wall_s > 0 and finite(r.last("U_L2"))
           and r.last("U_L2") > 0]
    if not pts:
        sec.note = "No ok run with both a wall time and a velocity error: figure skipped."
        return
    groups = group_by(pts, lambda r: (r.solver,) + tuple(r.p(k) for k in
                                                          study.relevant(rest, r.solver)))
    styles = solver_styles(study.solvers())
    fig, ax = plt.subplots(figsize=(8, 5.2))
    for (key, grp), c in zip(groups, colours(len(groups))):
        grp = sorted(grp, key=lambda r: num(r.p("cells")))
        x = [r.wall_s for r in grp]
        y = [r.last("U_L2") for r in grp]
        lab = study.label(grp[0], rest)
        style = styles[key[0]]
        ax.loglog(x, y, marker=style.marker, color=c, ms=6, ls=style.linestyle, lw=1.3, label=lab)
        for r, xi, yi in zip(grp, x, y):
            ax.annotate(f"{fmt(r.p('cells'))}", (xi, yi), textcoords="offset points",
                        xytext=(5, 4), fontsize=7.5, color=c)
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel(f"U_L2 at the latest time {DL}")
    ax.set_title("Work-precision (labels: cells per side)")
    ax.grid(True, which="both", alpha=0.3)
    legend(ax, loc="best")
    save_figure(fig, study, sec)
