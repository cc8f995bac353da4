"""The figures' shared style and helpers: colours, markers and line styles per solver, initial
state and norm; legends that stay readable; contour panels; saving a PNG."""
import os
import tempfile

import matplotlib

matplotlib.use("Agg")  # headless: the report runs on build machines without a display
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
import numpy as np  # noqa: E402

from .outputs import FILE_MODE  # noqa: E402

DPI = 110
# Each solver's colour, marker and line style. The toolkit's own solvers keep theirs in every
# study; any other name (an external code's label, e.g. pysph-wcsph) takes the styles below in the
# order of the sorted unknown names, so the same set of solvers is drawn the same way every time.
# The SPH's runs are named by their scheme (sph (eulerian), sph (lagrangian)); plain "sph" is a
# study from before that, drawn as the Eulerian scheme, the default.
KNOWN_SOLVER_STYLE = {"sonicLiquidFoam": ("tab:green", "o", "-"),
                      "sph": ("tab:purple", "^", "--"),
                      "sph (eulerian)": ("tab:purple", "^", "--"),
                      "sph (lagrangian)": ("indigo", "8", (0, (4, 1, 1, 1))),
                      "rhoPimpleFoam": ("tab:orange", "s", "-."),
                      "spectral": ("tab:brown", "*", (0, (1, 1)))}
OTHER_SOLVER_COLOURS = ["tab:cyan", "tab:olive", "tab:pink", "tab:gray", "navy", "maroon",
                        "darkgoldenrod", "teal"]
OTHER_SOLVER_MARKERS = ["D", "v", "P", "X", "<", ">", "p", "h"]
OTHER_SOLVER_LINESTYLES = [":", (0, (5, 1)), (0, (3, 1, 1, 1)), (0, (5, 2, 1, 2, 1, 2))]
INIT_COLOUR = {"classic": "tab:blue", "wc": "tab:red"}  # as the benchmark's figure
# The norms to draw come from summary.json's "orderNorms" (the toolkit's norm table), coloured in
# this order.
NORM_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink",
                "tab:olive", "tab:cyan", "tab:grey", "tab:red"]
CLASS_COLOUR = {"accurate": "#7bc47f", "degraded": "#f0b44c", "blown up": "#e06666",
                "not run": "#cccccc"}


class SolverStyle:
    def __init__(self, colour, marker, linestyle):
        self.colour, self.marker, self.linestyle = colour, marker, linestyle


def solver_styles(solvers):
    """solver name -> SolverStyle, for every name in `solvers` (see KNOWN_SOLVER_STYLE)."""
    out = {s: SolverStyle(*KNOWN_SOLVER_STYLE[s]) for s in solvers if s in KNOWN_SOLVER_STYLE}
    others = sorted({s for s in solvers if s not in KNOWN_SOLVER_STYLE})
    for k, s in enumerate(others):
        out[s] = SolverStyle(OTHER_SOLVER_COLOURS[k % len(OTHER_SOLVER_COLOURS)],
                             OTHER_SOLVER_MARKERS[k % len(OTHER_SOLVER_MARKERS)],
                             OTHER_SOLVER_LINESTYLES[k % len(OTHER_SOLVER_LINESTYLES)])
    return out


def tight_layout(fig):
    """fig.tight_layout(), leaving the figure's suptitle a band of its own at the top: matplotlib
    3.6's tight_layout does not see it, and on a tall figure it overlaps the first row's titles."""
    top = 1 - 0.45 / fig.get_figheight() if getattr(fig, "_suptitle", None) is not None else 1
    fig.tight_layout(rect=(0, 0, 1, top))


def save_figure(fig, study, sec):
    path = os.path.join(study.out, "figures", sec.name + ".png")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path), prefix=f".{sec.name}.", suffix=".tmp")
    os.close(fd)
    try:
        fig.savefig(tmp, format="png", dpi=DPI, bbox_inches="tight")
        os.chmod(tmp, FILE_MODE)
        os.replace(tmp, path)
    finally:
        plt.close(fig)
        if os.path.exists(tmp):
            os.unlink(tmp)
    sec.file = f"figures/{sec.name}.png"


MAX_LEGEND = 16


def legend(ax, **kw):
    # Many runs: smaller type and two columns, so the legend hides less of the curves; past
    # MAX_LEGEND a legend would cover the panel, so only the reference lines keep theirs.
    handles, labels = ax.get_legend_handles_labels()
    if len(handles) > MAX_LEGEND:
        keep = [(h, lab) for h, lab in zip(handles, labels)
                if lab.startswith(("exact", "slope"))]
        ax.text(0.99, 0.01, f"{len(handles) - len(keep)} runs, one shade each: numbers in "
                "the table", transform=ax.transAxes, ha="right", va="bottom", fontsize=7,
                color="0.35")
        if not keep:
            return None
        handles, labels = [h for h, _ in keep], [lab for _, lab in keep]
    count = len(handles)
    args = {"fontsize": 8 if count <= 10 else 6.5, "ncol": 1 if count <= 10 else 2,
            "framealpha": 0.85}
    args.update(kw)
    return ax.legend(handles, labels, **args)


def shade(base, k, n):
    """The k-th of n shades of one colour, darkest first: runs that share a colour but differ."""
    c = matplotlib.colors.to_rgb(base)
    f = 0.6 * k / (n - 1) if n > 1 else 0.0
    return tuple(x + (1 - x) * f for x in c)


def colours(n):
    cmap = plt.get_cmap("tab10" if n <= 10 else "tab20")
    return [cmap(i % cmap.N) for i in range(n)]


def panel(ax, x, y, v, title, cmap, symmetric=False):
    lo, hi = float(np.nanmin(v)), float(np.nanmax(v))
    if symmetric:
        m = max(abs(lo), abs(hi))
        lo, hi = -m, m
    if not (hi > lo):
        lo, hi = lo - 1.0, hi + 1.0
    # Round levels (1, 2, 2.5, 5 x 10^k steps) and ticks, printed to 2 significant digits
    # with an exponent shared by the bar, and zero as 0 rather than round-off.
    levels = matplotlib.ticker.MaxNLocator(nbins=16, symmetric=symmetric).tick_values(lo, hi)
    cs = ax.contourf(x, y, v, levels=levels, cmap=cmap, extend="both")
    ticks = matplotlib.ticker.MaxNLocator(nbins=6, symmetric=symmetric).tick_values(lo, hi)
    ticks = ticks[(ticks >= levels[0] - 1e-12 * (hi - lo)) & (ticks <= levels[-1] + 1e-12 * (hi - lo))]
    step = ticks[1] - ticks[0] if len(ticks) > 1 else hi - lo
    bar = ax.figure.colorbar(cs, ax=ax, shrink=0.85, ticks=ticks,
                             format=matplotlib.ticker.FuncFormatter(
                                 lambda t, _: "0" if abs(t) < 1e-6 * step else f"{t:.3g}"))
    bar.ax.tick_params(labelsize=8)
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=9.5)
    ax.set_xlabel("x", fontsize=8)
    ax.set_ylabel("y", fontsize=8)
    ax.tick_params(labelsize=7)


def not_available(ax, title):
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.text(0.5, 0.5, "not available", transform=ax.transAxes, ha="center", va="center",
            color="0.4")
    ax.set_title(title, fontsize=9)
