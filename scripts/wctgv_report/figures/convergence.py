"""Figure "convergence": each norm at the latest time against h = 1/cells, per solver and group."""
import numpy as np

from ..formatting import DL, Table
from ..measures import fixed_matches, order_label
from ..plotting import NORM_COLOURS, legend, plt, save_figure
from ..values import distinct, finite, group_by, num


def fig_convergence(study, sec):
    sec.table = Table(["solver", "fixed", "norm", "order", "cells", "errors"])
    for o in study.orders:
        sec.table.add(o.get("solver"), order_label(study, o), o.get("norm"), o.get("order"),
                      o.get("cells"), o.get("errors"))
    runs = [r for r in study.runs if r.ok and finite(r.p("cells"))]
    if len(distinct([r.p("cells") for r in runs])) < 2:
        sec.note = ("Fewer than two cell counts among the ok runs: no convergence to show, "
                    "figure skipped.")
        return
    rest = [k for k in study.vary if k != "cells"]
    # One panel per solver and group of the other varied parameters (as "orders" is grouped):
    # overlaying the groups would give one legend line per norm and group, unreadable.
    panels = []
    for solver in study.solvers(runs):
        mine = [r for r in runs if r.solver == solver]
        for _, grp in group_by(mine, lambda r: tuple(r.p(k) for k in study.relevant(rest, solver))):
            if len(distinct([r.p("cells") for r in grp])) >= 2:
                panels.append((solver, sorted(grp, key=lambda r: r.p("cells"))))
    if not panels:
        sec.note = ("No solver and parameter group has two or more cell counts: no "
                    "convergence to show, figure skipped.")
        return
    ncol = min(len(panels), 2)  # two across: readable at the page's width
    nrow = -(-len(panels) // ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(5.4 * ncol, 4.5 * nrow), squeeze=False)
    drew = False
    for n, (solver, grp) in enumerate(panels):
        ax = axes[n // ncol][n % ncol]
        drew |= convergence_panel(study, ax, solver, grp, rest)
    for n in range(len(panels), nrow * ncol):
        axes[n // ncol][n % ncol].set_visible(False)
    if not drew:
        plt.close(fig)
        sec.note = "No finite error norms at two or more cell counts: figure skipped."
        return
    fig.tight_layout()
    save_figure(fig, study, sec)


def convergence_panel(study, ax, solver, grp, rest):
    h = np.array([1.0 / r.p("cells") for r in grp])
    ref = None
    for k, spec in enumerate(study.order_norms):
        norm = spec["name"]
        e = np.array([abs(num(r.last(norm))) for r in grp])
        good = np.isfinite(e) & (e > 0)
        if good.sum() < 2:
            continue
        o = next((o for o in study.orders if o.get("solver") == solver and
                  o.get("norm") in (norm, "|" + norm + "|") and
                  fixed_matches(o.get("fixed") or {}, grp[0])), None)
        name = f"|{norm}|" if spec.get("kind") == "relerr" else norm  # a signed error
        lab = name + (f": order {o['order']:.2f}" if o and finite(o.get("order")) else "")
        ax.loglog(h[good], e[good], marker="o", ms=5, color=NORM_COLOURS[k % len(NORM_COLOURS)], lw=1.3, label=lab)
        if ref is None:
            ref = (h[good], e[good])
    if ref is not None:
        # Slope-2 line from the coarsest point, offset below so it does not hide the data.
        hh = np.array([ref[0].min(), ref[0].max()])
        y0 = ref[1][np.argmax(ref[0])] * 0.4
        ax.loglog(hh, y0 * (hh / hh.max()) ** 2, color="0.3", ls=(0, (4, 2)), lw=1.2,
                  label="slope 2 (reference)")
    group = study.label(grp[0], rest, solver=False, fallback=False)
    ax.set_title(solver + (f" ({group})" if group else ""), fontsize=10)
    ax.set_xlabel(f"h = 1/cells {DL}")
    ax.set_ylabel(f"error at the latest time {DL}")
    ax.grid(True, which="both", alpha=0.3)
    if ref is not None:
        legend(ax, loc="best")
    else:
        ax.text(0.5, 0.5, "no finite errors", transform=ax.transAxes, ha="center", color="0.4")
    return ref is not None
