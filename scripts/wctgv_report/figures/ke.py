"""Figure "ke": kinetic energy relative to each run's t = 0 value, one panel per Reynolds number."""
from ..formatting import DL, Table, fmt_re
from ..measures import ke_change
from ..plotting import legend, plt, save_figure, shade, solver_styles, tight_layout
from ..values import distinct, same_value


def fig_ke(study, sec):
    sec.table = Table(["case", "solver", "Re", "status", "ke(0)", "ke change to latest",
                       "exact change", "ke_relerr (latest)"], none_as={"Re": "inf"})
    for r in study.runs:
        change, exact = ke_change(r) if r.ok else (None, None)
        ke0 = float(r.series["ke"][0]) if r.has_series("ke") else None
        sec.table.add(r.case, r.solver, r.p("reynolds"), r.status, ke0, change, exact,
                      r.last("ke_relerr"))
    runs = [r for r in study.runs if r.ok and r.has_series("ke") and ke_change(r)[0] is not None]
    if not runs:
        sec.note = "No ok run with a kinetic-energy time series: figure skipped."
        return
    # ke(t)/ke(0) - 1 on a linear axis, one panel per Reynolds number: relative to each run's
    # own discrete t = 0 value, so a cell-average deficit at t = 0 is not read as a loss.
    # Colour: solver; line style: initial state; shade and width: resolution (finest darkest).
    res = distinct([r.p("reynolds") for r in runs])
    ncol = min(len(res), 4)
    nrow = -(-len(res) // ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(max(8.0, 5.2 * ncol), 4.6 * nrow),
                             squeeze=False)
    solver_style = solver_styles(study.solvers())
    cells = distinct([r.p("cells") for r in runs])
    inits = distinct([r.p("initialState") for r in runs])
    styles = ["-", "--", ":", "-."]
    for n, re in enumerate(res):
        ax = axes[n // ncol][n % ncol]
        here = [r for r in runs if same_value(r.p("reynolds"), re)]
        for r in here:
            ci = next(i for i, v in enumerate(cells) if same_value(v, r.p("cells")))
            k = len(cells) - 1 - ci  # finest first
            ii = next(i for i, v in enumerate(inits) if same_value(v, r.p("initialState")))
            t, ke = r.series["time"], r.series["ke"]
            ax.plot(t, 100.0 * (ke / ke[0] - 1.0),
                    color=shade(solver_style[r.solver].colour, k, len(cells)),
                    ls=styles[ii % len(styles)], lw=2.0 - 0.8 * k / max(len(cells) - 1, 1),
                    label=study.label(r))
        best = max((r for r in here if r.has_series("ke_exact")),
                   key=lambda r: len(r.series["time"]), default=None)
        if best is not None:
            t, ke = best.series["time"], best.series["ke_exact"]
            ax.plot(t, 100.0 * (ke / ke[0] - 1.0), color="k", lw=1.0, ls=(0, (5, 3)),
                    label="exact F(t)² - 1")
        ax.axhline(0, color="0.5", lw=0.5)
        ax.set_title(f"Re={fmt_re(re)}", fontsize=10)
        ax.set_xlabel(f"time t {DL}")
        ax.set_ylabel("ke(t) / ke(0) - 1 [%]")
        ax.grid(True, alpha=0.3)
        legend(ax, loc="lower left")
    for n in range(len(res), nrow * ncol):
        axes[n // ncol][n % ncol].set_visible(False)
    fig.suptitle("Kinetic energy relative to each run's own t = 0 value (colour: solver, "
                 "line style: initial state, darker: finer)", fontsize=11)
    tight_layout(fig)
    save_figure(fig, study, sec)
