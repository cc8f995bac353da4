"""Figure "centrePressure": the centre-pressure error of the classic and wc starts, and the
table of their acoustic noise."""
from ..formatting import DL, KEY_SHORT, Table, fmt, fmt_re
from ..measures import noise_groups
from ..plotting import INIT_COLOUR, legend, plt, save_figure, shade
from ..values import distinct, finite, num, same_value


def noise_table(study):
    """The acoustic noise of classic against wc, per solver and the other parameters: the
    table of the centre-pressure figure (the findings' sentences: noise_findings)."""
    others, groups = noise_groups(study)
    table = Table(["solver"] + [KEY_SHORT.get(k, k) for k in others] + [
        "noise classic", "noise wc", "ratio wc/classic",
        "mean-free noise classic", "mean-free noise wc", "mean-free ratio wc/classic"],
        none_as={"Re": "inf"})

    def pick(runs, init):
        r = next((r for r in runs if r.p("initialState") == init and r.ok), None)
        return (r.noise, r.noise_mf) if r else (None, None)

    def ratio(a, b):
        return a / b if finite(a) and finite(b) and b != 0 else None

    for key, runs in groups:
        (nc, nmc), (nw, nmw) = pick(runs, "classic"), pick(runs, "wc")
        if nc is None and nw is None:
            continue
        rt = ratio(nw, nc)
        table.add(key[0], *key[1:], nc, nw, rt, nmc, nmw, ratio(nmw, nmc))
    return table


def fig_centre_pressure(study, sec):
    sec.table = noise_table(study)
    runs = [r for r in study.runs if r.ok and r.has_series("pCentre_relerr")]
    if not runs:
        sec.note = "No ok run with a centre-pressure time series: figure skipped."
        return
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
            here = [r for r in runs if r.solver == solver and same_value(r.p("mach"), ma) and
                    same_value(r.p("reynolds"), re)]
            # Several runs of one initial state in a panel (e.g. cells varied): shades of it,
            # the finest darkest and thickest.
            here.sort(key=lambda r: -num(r.p("cells")) if finite(r.p("cells")) else 0)
            seen = {}
            for r in here:
                init = r.p("initialState")
                n = sum(1 for q in here if q.p("initialState") == init)
                k = seen.setdefault(init, 0)
                seen[init] += 1
                c = shade(INIT_COLOUR.get(init, "tab:gray"), k, n)
                ax.plot(r.series["time"], r.series["pCentre_relerr"], color=c,
                        ls="-" if init == "wc" else "--", lw=1.8 - 0.5 * k / max(n - 1, 1),
                        label=study.label(r, ["initialState"] + rest, solver=False))
            ax.axhline(0, color="k", lw=0.6)
            ax.set_title(f"{solver}: Ma={fmt(ma)}, Re={fmt_re(re)}", fontsize=10)
            ax.grid(True, alpha=0.3)
            if i == len(rows) - 1:
                ax.set_xlabel(f"time t {DL}")
            if j == 0:
                ax.set_ylabel("(p_c - p_c,exact) / p_c,exact")
            if here:
                legend(ax, loc="upper right")
    fig.suptitle("Centre-pressure error: classic start (blue, dashed) vs wc start (red, solid);"
                 " each row its own scale")
    fig.tight_layout()
    save_figure(fig, study, sec)
