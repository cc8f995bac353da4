"""Figure "contours": pressure and vorticity of each solver against the analytic fields."""
import os

import numpy as np

from ..formatting import Table, fmt
from ..inputs import read_contours
from ..plotting import not_available, panel, plt, save_figure, tight_layout


def fig_contours(study, sec):
    got = read_contours(study)
    sec.table = Table(["solver", "field", "L2 error", "max |error|"])
    if got is None:
        where = os.path.join(study.out, "data", "contours.json")
        sec.note = (f"No contour data ({where} is missing): figure skipped; "
                    "`wctgv report` writes it for a study that asks for contours.")
        return
    meta, cols = got
    solvers = meta["solvers"]
    x, y = cols["x"], cols["y"]
    # Per field two rows: the fields (analytic, then each solver) and below each solver's
    # error; three panels across keep the figure readable at the page's width.
    ncol = 1 + len(solvers)
    fig, axes = plt.subplots(4, ncol, figsize=(4.0 * ncol + 0.4, 13.6), squeeze=False)
    for i, field in enumerate(("p", "omega")):
        top, low = axes[2 * i], axes[2 * i + 1]
        exact = cols[f"{field}_exact"]
        # Pressure mean-free: a solver's mean pressure follows its total mass (rho = 1 + eps p),
        # an offset that would saturate the maps and hide the shape of its error.
        def shown(v):
            return v - np.nanmean(v) if field == "p" else v
        name = "p - mean(p)" if field == "p" else "omega"
        panel(top[0], x, y, shown(exact), f"{name}: analytic", "viridis")
        low[0].axis("off")
        low[0].text(0.5, 0.5, f"{name}:\nerror of each solver\n= solver - exact\n(its own scale)", ha="center", va="center",
                    fontsize=11, color="0.3", transform=low[0].transAxes)
        for j, s in enumerate(solvers):
            v = cols[f"{field}_{s}"]
            if not np.isfinite(v).any():
                not_available(top[1 + j], f"{name}: {s}")
                not_available(low[1 + j], f"{name} error: {s}")
                sec.table.add(s, field, None, None)
                continue
            err = shown(v) - shown(exact)
            good = np.isfinite(err)
            sec.table.add(s, name, float(np.sqrt(np.mean(err[good] ** 2))),
                          float(np.max(np.abs(err[good]))))
            # Each solver its own colour range, fields and errors alike.
            panel(top[1 + j], x, y, shown(v), f"{name}: {s}", "viridis")
            panel(low[1 + j], x, y, err, f"{name} error: {s}", "RdBu_r", symmetric=True)
    fig.suptitle(f"case {meta.get('case', '?')}, t = {fmt(meta.get('time'))}, "
                 f"{meta['cells']}² cell centres; each panel its own colour range")
    tight_layout(fig)
    save_figure(fig, study, sec)
