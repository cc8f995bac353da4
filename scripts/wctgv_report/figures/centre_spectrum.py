"""Figure "centreSpectrum": the strongest peaks of each run's amplitude spectrum of the
centre-pressure error, classic against wc start, beside the acoustic modes the theory predicts
for the classic start's O(Ma) error (f = c0 |k| / 2 pi). The spectrum is the toolkit's
(summary.json's centreSpectrum, computed from the per-step history): drawn, not recomputed."""
import matplotlib.transforms

from ..formatting import KEY_SHORT, Table, fmt, fmt_re
from ..measures import mode_label, nearest_mode
from ..plotting import INIT_COLOUR, legend, plt, save_figure, shade, tight_layout
from ..values import distinct, finite, num, same_value


def panels(study):
    """[(solver, Reynolds number, Mach number, runs with a spectrum, predicted modes)]: one per
    panel of the figure, a row per solver and Reynolds number, a column per Mach number."""
    runs = [r for r in study.runs if r.ok and r.spectrum is not None]
    if not runs:
        return []
    machs = distinct([r.p("mach") for r in runs])
    out = []
    for solver in study.solvers(runs):
        for re in distinct([r.p("reynolds") for r in runs if r.solver == solver]):
            for ma in machs:
                here = [r for r in runs if r.solver == solver and same_value(r.p("reynolds"), re)
                        and same_value(r.p("mach"), ma)]
                modes = here[0].spectrum["acousticModes"] if here else []
                out.append((solver, re, ma, here, modes))
    return out


def spectrum_table(study, found):
    rest = [k for k in study.vary if k not in ("mach", "reynolds")]
    table = Table(["solver", "Ma", "Re"] + [KEY_SHORT.get(k, k) for k in rest] + [
        "strongest frequency", "amplitude", "nearest mode |k|/2π", "mode frequency",
        "offset", "peaks"], none_as={"Re": "inf"})
    for solver, re, ma, runs, modes in found:
        for r in runs:
            peaks = r.spectrum["peaks"]
            top = peaks[0] if peaks else {"frequency": None, "amplitude": None}
            m = nearest_mode(top["frequency"], modes)
            offset = (top["frequency"] / m["frequency"] - 1) if m and m["frequency"] else None
            table.add(solver, ma, re, *[r.p(k) if k in study.relevant([k], solver) else None
                                        for k in rest],
                      top["frequency"], top["amplitude"], mode_label(m["k"]) if m else None,
                      m["frequency"] if m else None, offset, len(peaks))
    return table


# A peak this far below the panel's strongest is the window's leakage or round-off (7e-12 at
# f = 1141 beside 1e-2 at f = 32 on 64^2), not a sound of the flow: it is not drawn.
SHOWN_BELOW_STRONGEST = 1e-4


def shown_peaks(run, panel_runs):
    """The peaks of `run` the figure draws: finite, and within SHOWN_BELOW_STRONGEST of the
    strongest peak of the panel's runs."""
    def ok(p):
        return finite(p["frequency"]) and finite(p["amplitude"]) and p["amplitude"] > 0
    strongest = max([p["amplitude"] for r in panel_runs for p in r.spectrum["peaks"] if ok(p)],
                    default=0.0)
    return [p for p in run.spectrum["peaks"]
            if ok(p) and p["amplitude"] >= SHOWN_BELOW_STRONGEST * strongest]


def fig_centre_spectrum(study, sec):
    found = panels(study)
    sec.table = spectrum_table(study, found)
    without = sorted({r.solver for r in study.runs if r.ok and r.spectrum is None})
    if not found:
        sec.note = ("No ok run with a centre-pressure history (centre.csv), so no spectrum: "
                    "figure skipped.")
        return
    rows = []
    for solver, re, ma, runs, modes in found:
        if (solver, re) not in rows:
            rows.append((solver, re))
    machs = distinct([p[2] for p in found])
    fig, axes = plt.subplots(len(rows), len(machs), squeeze=False,
                             figsize=(max(7.5, 4.8 * len(machs) + 1), 3.3 * len(rows) + 0.7))
    rest = [k for k in study.vary if k not in ("mach", "reynolds", "initialState")]
    for solver, re, ma, runs, modes in found:
        ax = axes[rows.index((solver, re))][machs.index(ma)]
        drawn = {r.case: shown_peaks(r, runs) for r in runs}
        amps = [p["amplitude"] for ps in drawn.values() for p in ps]
        floor = min(amps) / 3 if amps else 1e-6
        top = max([m["frequency"] for m in modes if finite(m["frequency"])] +
                  [p["frequency"] for ps in drawn.values() for p in ps] + [1.0])
        # The predicted modes first, under the stems; one whose standing-wave pattern is zero
        # at the centre (atCentre false) faint.
        mark = matplotlib.transforms.blended_transform_factory(ax.transData, ax.transAxes)
        for m in modes:
            if not finite(m["frequency"]):
                continue
            heard = m.get("atCentre") is not False
            ax.axvline(m["frequency"], color="0.35" if heard else "0.75", lw=0.8,
                       ls="--" if heard else ":", zorder=1)
            ax.text(m["frequency"], 0.98, mode_label(m["k"]), transform=mark, rotation=90,
                    ha="right", va="top", fontsize=7, color="0.3" if heard else "0.6")
        runs = sorted(runs, key=lambda r: (r.p("initialState") == "wc",
                                           -num(r.p("cells")) if finite(r.p("cells")) else 0))
        seen = {}
        for r in runs:
            init = r.p("initialState")
            n = sum(1 for q in runs if q.p("initialState") == init)
            k = seen.setdefault(init, 0)
            seen[init] += 1
            c = shade(INIT_COLOUR.get(init, "tab:gray"), k, n)
            f = [p["frequency"] for p in drawn[r.case]]
            a = [p["amplitude"] for p in drawn[r.case]]
            wc = init == "wc"
            # wc on top and narrower, so that a classic stem at the same frequency shows.
            ax.vlines(f, floor, a, color=c, lw=1.2 if wc else 2.4, zorder=3 if wc else 2)
            ax.plot(f, a, "D" if wc else "o", color=c, ms=4 if wc else 6, zorder=3 if wc else 2,
                    ls="none", label=study.label(r, ["initialState"] + rest, solver=False))
        ax.set_yscale("log")
        ax.set_ylim(floor, max(amps) * 3 if amps else 1.0)  # each panel its own scale
        ax.set_xlim(0, 1.12 * top)
        ax.set_title(f"{solver}: Ma={fmt(ma)}, Re={fmt_re(re)}", fontsize=10)
        ax.grid(True, alpha=0.3, which="both", axis="y")
        ax.set_xlabel("frequency [1 / dimensionless time]", fontsize=8)
        if machs.index(ma) == 0:
            ax.set_ylabel("amplitude / (F²/2)")
        if runs:
            legend(ax, loc="best")
        else:
            ax.text(0.5, 0.5, "no history", transform=ax.transAxes, ha="center", color="0.4")
    fig.suptitle("Centre-pressure error spectrum: peaks of the classic (blue) and wc (red) "
                 "starts; dashed: predicted acoustic modes, labelled |k|/2π (f = c0 |k|/2π); "
                 "each panel its own scale", fontsize=11)
    tight_layout(fig)
    save_figure(fig, study, sec)
    notes = ["Up to 5 strongest peaks per run (summary.json's centreSpectrum: the error over "
             "F²/2, linear trend removed, Hann window); peaks below 10⁻⁴ of the panel's strongest are not drawn "
             "(the table's count has them); the table's offset: the strongest peak's frequency "
             "over its nearest mode's, minus 1."]
    if any(m.get("atCentre") is False for f in found for m in f[4]):
        notes.append("Dotted: a mode whose standing-wave pattern is zero at the centre "
                     "(atCentre false), heard there through the vortex's advection of it.")
    if without:
        notes.append(f"{', '.join(without)}: no per-step history, no spectrum.")
    sec.note = " ".join(notes)
