#!/usr/bin/env python3
"""Render the report of a wctgv study: figures, report.md, index.html and summary.json.

    python3 scripts/report.py STUDY_DIR OUT_DIR

Called by `wctgv report STUDY_DIR` after it has written the contour data to OUT_DIR/data/.
Reads STUDY_DIR/summary.json and STUDY_DIR/results.csv (and OUT_DIR/data/contours.json when
the study asks for contours). Exit status: 0 success; 3 a bad input (one line on stderr, the
toolkit's input-error code); 2 a wrong command line; 1 a figure failed to render (the rest of
the report is still written); 4 numpy/matplotlib missing.
"""
import base64
import csv
import html
import json
import math
import os
import sys
import tempfile
import traceback

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")  # headless: the report runs on build machines without a display
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.patches import Rectangle
    import matplotlib.ticker
except ImportError as missing:
    # `python3` on PATH may be a pyenv/venv interpreter without Debian's python3-matplotlib,
    # while /usr/bin/python3 has it: retry there once rather than fail the whole report.
    system = "/usr/bin/python3"
    if (os.environ.get("WCTGV_REPORT_REEXEC") != "1" and os.path.exists(system)
            and os.path.realpath(sys.executable) != os.path.realpath(system)):
        os.environ["WCTGV_REPORT_REEXEC"] = "1"
        os.execv(system, [system] + sys.argv)
    print(f"report.py: error: {missing}: needs python3-numpy and python3-matplotlib "
          "(apt-get install -y python3-matplotlib python3-numpy)", file=sys.stderr)
    sys.exit(4)

INPUT_ERROR = 3
DPI = 110
FIGURES = {  # name -> title; the order of the report follows summary.json's "figures"
    "centrePressure": "Centre pressure: acoustic noise of the initial state",
    "ke": "Kinetic energy decay",
    "convergence": "Convergence under mesh/particle refinement",
    "workPrecision": "Work-precision: velocity error against run time",
    "stability": "Stability map and error growth",
    "contours": "Pressure and vorticity fields against the analytic solution",
}
SOLVER_LINESTYLE = {"sonicLiquidFoam": "-", "rhoPimpleFoam": "-.", "sph": "--"}
SOLVER_MARKER = {"sonicLiquidFoam": "o", "rhoPimpleFoam": "s", "sph": "^"}
INIT_COLOUR = {"classic": "tab:blue", "wc": "tab:red"}  # as the benchmark's figure
KEY_SHORT = {"mach": "Ma", "reynolds": "Re", "cells": "N"}
# The norms to draw come from summary.json's "orderNorms" (the toolkit's norm table), coloured in
# this order.
NORM_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink",
                "tab:olive", "tab:cyan", "tab:grey", "tab:red"]
DL = "[dimensionless]"


class InputError(Exception):
    def __init__(self, path, what):
        super().__init__(f"{path}: {what}")


# ---------------------------------------------------------------- values and tables

def finite(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def num(v):
    """A float for plotting, nan for anything that is not a finite number."""
    return float(v) if finite(v) else math.nan


def fmt(v, none="—"):
    if v is None:
        return none
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        return f"{v:.4g}"
    if isinstance(v, (list, tuple)):
        return " / ".join(fmt(x, none) for x in v)
    return str(v)


def fmt_re(v):
    return fmt(v, none="inf")  # reynolds null means inviscid


def same_value(a, b):
    if finite(a) and finite(b):
        return math.isclose(float(a), float(b), rel_tol=1e-9, abs_tol=1e-300)
    if isinstance(a, str) and isinstance(b, str) and a.lower() in ("inf", "") and b.lower() in (
            "inf", ""):
        return True
    return a == b


def jsonable(v):
    """JSON has no nan/inf: those become null, everything else stays exactly as read."""
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, dict):
        return {k: jsonable(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [jsonable(x) for x in v]
    if isinstance(v, np.generic):
        return jsonable(v.item())
    return v


class Table:
    """One table, rendered three ways from the same raw rows so md, html and json agree."""

    def __init__(self, columns, rows=None, none_as=None):
        self.columns = list(columns)
        self.rows = [list(r) for r in (rows or [])]
        self.none_as = none_as or {}  # column -> how a null is shown (e.g. Re: "inf")

    def add(self, *row):
        self.rows.append(list(row))

    def _cells(self, row):
        return [fmt(v, self.none_as.get(c, "—")) for c, v in zip(self.columns, row)]

    def markdown(self):
        def esc(s):
            return s.replace("|", "\\|").replace("\n", " ")
        out = ["| " + " | ".join(esc(c) for c in self.columns) + " |",
               "|" + "|".join("---" for _ in self.columns) + "|"]
        out += ["| " + " | ".join(esc(c) for c in self._cells(r)) + " |" for r in self.rows]
        return "\n".join(out)

    def html(self):
        head = "".join(f"<th>{html.escape(c)}</th>" for c in self.columns)
        def td(v, text):
            numeric = isinstance(v, (int, float)) and not isinstance(v, bool)
            return f"<td class=\"n\">{html.escape(text)}</td>" if numeric else \
                f"<td>{html.escape(text)}</td>"
        body = "".join("<tr>" + "".join(td(v, c) for v, c in zip(r, self._cells(r))) + "</tr>"
                       for r in self.rows)
        return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"

    def json(self):
        return {"columns": self.columns, "rows": jsonable(self.rows)}


class Section:
    """What one figure contributes: the PNG (or why not), its table, its key findings."""

    def __init__(self, name):
        self.name = name
        self.title = FIGURES.get(name, name)
        self.file = None
        self.table = None
        self.note = None
        self.findings = []


# ---------------------------------------------------------------- inputs

class Run:
    def __init__(self, d, index, path):
        where = f"runs[{index}]"
        if not isinstance(d, dict):
            raise InputError(path, f"{where}: expected an object")
        for key in ("case", "solver", "status"):
            if not isinstance(d.get(key), str) or not d[key]:
                raise InputError(path, f"{where}: expected a string \"{key}\"")
        if d["status"] not in ("ok", "failed", "missing"):
            raise InputError(path, f"{where}: expected \"status\" ok, failed or missing, "
                                   f"got {d['status']!r}")
        self.case, self.solver, self.status = d["case"], d["solver"], d["status"]
        self.message = d.get("message") or ""
        self.failed_at = d.get("failedAt")
        self.reached = d.get("reachedTime")
        self.wall_s, self.cpu_s = d.get("wall_s"), d.get("cpu_s")
        params = d.get("params") or {}
        if not isinstance(params, dict):
            raise InputError(path, f"{where}: expected \"params\" to be an object")
        self.params = params
        self.noise = d.get("acousticNoise")
        self.noise_mf = d.get("acousticNoiseMeanFree")
        latest = d.get("latest")
        self.latest = latest if isinstance(latest, dict) else {}
        self.series = {}  # column -> np.array over time, from results.csv

    @property
    def ok(self):
        return self.status == "ok"

    def p(self, key):
        return self.params.get(key)

    def last(self, col):
        """The value at the latest time: summary.json's "latest", else results.csv's last row."""
        if col in self.latest:
            return self.latest[col]
        s = self.series.get(col)
        if s is not None and len(s):
            return float(s[-1])
        return None

    def has_series(self, col):
        s = self.series.get(col)
        return s is not None and "time" in self.series and np.isfinite(s).any()


class Study:
    def __init__(self, study_dir, out_dir):
        self.dir, self.out = study_dir, out_dir  # as given: the report quotes the command
        path = os.path.join(study_dir, "summary.json")
        try:
            with open(path, encoding="utf-8") as f:
                s = json.load(f)
        except FileNotFoundError:
            raise InputError(path, "expected the study's summary.json (run `wctgv study` first)")
        except (json.JSONDecodeError, UnicodeDecodeError) as e:
            raise InputError(path, f"expected valid JSON ({e})")
        if not isinstance(s, dict):
            raise InputError(path, "expected a JSON object")
        for key in ("study", "command"):
            if not isinstance(s.get(key), str):
                raise InputError(path, f"expected a string \"{key}\"")
        for key in ("figures", "runs"):
            if not isinstance(s.get(key), list):
                raise InputError(path, f"expected a list \"{key}\"")
        if not all(isinstance(x, str) for x in s["figures"]):
            raise InputError(path, "expected \"figures\" to be a list of names")
        vary = s.get("vary") or []
        if not isinstance(vary, list) or not all(isinstance(x, str) for x in vary):
            raise InputError(path, "expected \"vary\" to be a list of parameter names")
        orders = s.get("orders") or []
        if not isinstance(orders, list) or not all(isinstance(o, dict) for o in orders):
            raise InputError(path, "expected \"orders\" to be a list of objects")
        self.name, self.command = s["study"], s["command"]
        self.title = s.get("title") or f"wctgv study: {self.name}"
        self.figures, self.vary, self.orders = s["figures"], vary, orders
        norms = s.get("orderNorms") or []
        if not isinstance(norms, list) or not all(isinstance(n, dict) and
                                                  isinstance(n.get("name"), str) for n in norms):
            raise InputError(path, "expected \"orderNorms\" to be a list of objects with a name")
        self.order_norms = norms
        self.runs = [Run(r, i, path) for i, r in enumerate(s["runs"])]
        self._read_results()

    def _read_results(self):
        path = os.path.join(self.dir, "results.csv")
        if not os.path.exists(path):
            # A study that has not run anything yet may have no results at all; with a run
            # that says ok, the time series are part of the contract.
            if any(r.ok for r in self.runs):
                raise InputError(path, "expected the per-time results of the study's ok runs")
            return
        try:
            with open(path, newline="", encoding="utf-8") as f:
                reader = csv.DictReader(f)
                header = reader.fieldnames or []
                for col in ("case", "solver", "time"):
                    if col not in header:
                        raise InputError(path, f"expected a column \"{col}\"")
                rows = {}
                for row in reader:
                    rows.setdefault((row["case"], row["solver"]), []).append(row)
        except (UnicodeDecodeError, csv.Error) as e:
            raise InputError(path, f"expected CSV ({e})")
        numeric = [c for c in header if c not in ("case", "solver", "status")]
        for run in self.runs:
            got = rows.get((run.case, run.solver))
            if not got:
                continue
            table = {c: np.array([to_float(r.get(c)) for r in got]) for c in numeric}
            order = np.argsort(table["time"], kind="stable")
            run.series = {c: v[order] for c, v in table.items()}

    # Labels that say what differs between runs, not everything about them.
    def label(self, run, keys=None, solver=True, fallback=True):
        keys = relevant(self.vary if keys is None else keys, run.solver)
        parts = [run.solver] if solver else []
        for k in keys:
            v = run.p(k)
            if k == "initialState":
                parts.append(fmt(v))
            elif k == "reynolds":
                parts.append(f"Re={fmt_re(v)}")
            else:
                # In an SPH run's label sph.courant can only be SPH's: drop the prefix.
                name = k[4:] if run.solver == "sph" and k.startswith("sph.") else k
                parts.append(f"{KEY_SHORT.get(k, name)}={fmt(v)}")
        # Nothing varied to tell runs apart: the case name does (unless the caller wants "").
        return " ".join(parts) if parts or not fallback else run.case

    def solvers(self, runs=None):
        out = []
        for r in (self.runs if runs is None else runs):
            if r.solver not in out:
                out.append(r.solver)
        return out

    def command_line(self):
        return f"wctgv report {self.dir}"


MESH_ONLY = {"courant", "cellValue", "solver", "format"}  # as the study runs them (spec.cpp)


def relevant(keys, solver):
    """The keys that mean something for this solver: sph.* only for SPH, MESH_ONLY not for it."""
    if solver == "sph":
        return [k for k in keys if k not in MESH_ONLY]
    return [k for k in keys if not k.startswith("sph.")]


def to_float(s):
    if s is None:
        return math.nan
    s = s.strip()
    if not s:
        return math.nan
    try:
        return float(s)
    except ValueError:
        return math.nan


def distinct(values):
    """Distinct values in a stable, readable order: numbers sorted (None = inviscid last)."""
    out = []
    for v in values:
        if not any(same_value(v, u) for u in out):
            out.append(v)
    if all(v is None or finite(v) for v in out):
        out.sort(key=lambda v: (v is None, v if v is not None else 0))
    return out


def group_by(runs, key):
    groups = []
    for r in runs:
        k = key(r)
        for g in groups:
            if all(same_value(a, b) for a, b in zip(g[0], k)):
                g[1].append(r)
                break
        else:
            groups.append((k, [r]))
    return groups


# ---------------------------------------------------------------- output helpers

def _umask():
    old = os.umask(0)
    os.umask(old)
    return old


FILE_MODE = 0o666 & ~_umask()  # mkstemp makes 0600 files; a report is for others to read


def atomic_write(path, data):
    d = os.path.dirname(path)
    os.makedirs(d, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=d, prefix="." + os.path.basename(path) + ".", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data if isinstance(data, bytes) else data.encode("utf-8"))
        os.chmod(tmp, FILE_MODE)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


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


# ---------------------------------------------------------------- figures

SOLVER_COLOUR = ["tab:green", "tab:purple", "tab:orange", "tab:brown"]  # by solver, in order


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
    solvers = study.solvers(runs)
    cells = distinct([r.p("cells") for r in runs])
    inits = distinct([r.p("initialState") for r in runs])
    styles = ["-", "--", ":", "-."]
    for n, re in enumerate(res):
        ax = axes[n // ncol][n % ncol]
        here = [r for r in runs if same_value(r.p("reynolds"), re)]
        for r in here:
            si = solvers.index(r.solver)
            ci = next(i for i, v in enumerate(cells) if same_value(v, r.p("cells")))
            k = len(cells) - 1 - ci  # finest first
            ii = next(i for i, v in enumerate(inits) if same_value(v, r.p("initialState")))
            t, ke = r.series["time"], r.series["ke"]
            ax.plot(t, 100.0 * (ke / ke[0] - 1.0),
                    color=shade(SOLVER_COLOUR[si % len(SOLVER_COLOUR)], k, len(cells)),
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
    fig.tight_layout()
    save_figure(fig, study, sec)


def noise_groups(study):
    """Pairs of classic and wc runs that differ in nothing else: the benchmark's comparison."""
    others = [k for k in study.vary if k != "initialState"]
    for k in ("mach", "reynolds"):
        if k not in others:
            others.insert(0 if k == "mach" else 1, k)
    def key(r):
        mine = relevant(others, r.solver)
        return (r.solver,) + tuple(r.p(k) if k in mine else None for k in others)
    groups = group_by(study.runs, key)
    order = study.solvers()
    groups.sort(key=lambda g: order.index(g[0][0]))  # stable: each solver's rows together
    return others, groups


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


def fixed_matches(fixed, run):
    return all(same_value(run.p(k), v) for k, v in fixed.items() if k in run.params)


def order_label(o):
    fixed = o.get("fixed") or {}
    fixed = {k: fixed[k] for k in relevant(list(fixed), o.get("solver"))}
    return ", ".join(f"{KEY_SHORT.get(k, k)}={fmt_re(v) if k == 'reynolds' else fmt(v)}"
                     for k, v in fixed.items())


def fig_convergence(study, sec):
    sec.table = Table(["solver", "fixed", "norm", "order", "cells", "errors"])
    for o in study.orders:
        sec.table.add(o.get("solver"), order_label(o), o.get("norm"), o.get("order"),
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
        for _, grp in group_by(mine, lambda r: tuple(r.p(k) for k in relevant(rest, solver))):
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
                                                          relevant(rest, r.solver)))
    fig, ax = plt.subplots(figsize=(8, 5.2))
    for (key, grp), c in zip(groups, colours(len(groups))):
        grp = sorted(grp, key=lambda r: num(r.p("cells")))
        x = [r.wall_s for r in grp]
        y = [r.last("U_L2") for r in grp]
        lab = study.label(grp[0], rest)
        ax.loglog(x, y, marker=SOLVER_MARKER.get(key[0], "D"), color=c, ms=6,
                  ls=SOLVER_LINESTYLE.get(key[0], ":"), lw=1.3, label=lab)
        for r, xi, yi in zip(grp, x, y):
            ax.annotate(f"{fmt(r.p('cells'))}", (xi, yi), textcoords="offset points",
                        xytext=(5, 4), fontsize=7.5, color=c)
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel(f"U_L2 at the latest time {DL}")
    ax.set_title("Work-precision (labels: cells per side)")
    ax.grid(True, which="both", alpha=0.3)
    legend(ax, loc="best")
    save_figure(fig, study, sec)


def work_precision_winner(study, pts):
    """At the smallest error every solver reaches, the solver that gets there in least wall time."""
    by = {s: [r for r in pts if r.solver == s] for s in study.solvers(pts)}
    if len(by) < 2:
        return f"only one solver ({next(iter(by))})"
    lo = {s: min(r.last("U_L2") for r in rs) for s, rs in by.items()}
    hi = {s: max(r.last("U_L2") for r in rs) for s, rs in by.items()}
    level = max(lo.values())
    if level > min(hi.values()):
        ranges = ", ".join(f"{s} {fmt(lo[s])}..{fmt(hi[s])}" for s in by)
        return f"no overlap (U_L2 ranges: {ranges})"
    cost = {s: min(r.wall_s for r in rs if r.last("U_L2") <= level) for s, rs in by.items()}
    best = min(cost, key=cost.get)
    times = ", ".join(f"{s} {fmt(cost[s])} s" for s in by)
    return f"{best} is faster at U_L2 <= {fmt(level)} ({times})"


def running_noise(r):
    """The acoustic-noise measure accumulated up to each time: its last value is acousticNoise.

    Same definition as the toolkit's: RMS over the written times of (p_c - p_c,exact) / (F^2/2),
    with F^2/2 = 2 ke_exact.
    """
    s = r.series
    e = (s["pCentre"] - s["pCentre_exact"]) / (2.0 * s["ke_exact"])
    rms = np.sqrt(np.cumsum(e * e) / np.arange(1, len(e) + 1))
    return np.where(rms > 0, rms, np.nan)  # t = 0 has no error yet: nothing to put on a log axis


CLASS_COLOUR = {"accurate": "#7bc47f", "degraded": "#f0b44c", "blown up": "#e06666",
                "not run": "#cccccc"}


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
    fig.tight_layout()
    save_figure(fig, study, sec)


def map_keys(study, solver):
    """The map's axes: the first two varied keys other than cells that matter to the solver."""
    keys = [k for k in relevant(study.vary, solver) if k != "cells"][:2]
    if not keys and "cells" in study.vary:
        keys = ["cells"]
    return keys


def stability_map(study, ax, solver, keys):
    runs = [r for r in study.runs if r.solver == solver]
    xk = keys[0] if keys else None
    yk = keys[1] if len(keys) > 1 else None
    xs = distinct([r.p(xk) for r in runs]) if xk else [None]
    ys = distinct([r.p(yk) for r in runs]) if yk else [None]
    extra = [k for k in relevant(study.vary, solver) if k not in keys]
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
        lab = study.label(r, relevant(study.vary, solver), solver=False) + (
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


def read_contours(study):
    data = os.path.join(study.out, "data")
    path = os.path.join(data, "contours.json")
    if not os.path.exists(path):
        return None
    try:
        with open(path, encoding="utf-8") as f:
            meta = json.load(f)
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise InputError(path, f"expected valid JSON ({e})")
    if not isinstance(meta, dict):
        raise InputError(path, "expected a JSON object")
    if not isinstance(meta.get("solvers"), list) or not all(
            isinstance(s, str) for s in meta["solvers"]):
        raise InputError(path, "expected a list of names \"solvers\"")
    if not isinstance(meta.get("cells"), int) or meta["cells"] < 2:
        raise InputError(path, "expected an integer \"cells\" >= 2")
    csv_path = os.path.join(data, meta.get("file") or "contours.csv")
    try:
        with open(csv_path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            rows = [r for r in reader if r]
    except FileNotFoundError:
        raise InputError(csv_path, "expected the contour data named in contours.json")
    except (UnicodeDecodeError, csv.Error) as e:
        raise InputError(csv_path, f"expected CSV ({e})")
    need = ["x", "y", "p_exact", "omega_exact"] + [
        f"{f}_{s}" for s in meta["solvers"] for f in ("p", "omega")]
    missing = [c for c in need if not header or c not in header]
    if missing:
        raise InputError(csv_path, f"expected the columns {', '.join(missing)}")
    n = meta["cells"]
    if len(rows) != n * n:
        raise InputError(csv_path, f"expected {n * n} rows (cells x cells), got {len(rows)}")
    try:
        cols = {c: np.array([to_float(r[header.index(c)]) for r in rows]).reshape(n, n)
                for c in need}
    except IndexError:
        raise InputError(csv_path, "expected every row to have all the columns")
    return meta, cols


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
    fig.tight_layout()
    save_figure(fig, study, sec)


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


RENDER = {"centrePressure": fig_centre_pressure, "ke": fig_ke, "convergence": fig_convergence,
          "workPrecision": fig_work_precision, "stability": fig_stability,
          "contours": fig_contours}


# ---------------------------------------------------------------- findings

# Thresholds of the stability classes (stated in the definitions and the map's legend).
KE_DEGRADED = 0.10  # |ke change from t = 0 minus the exact change| past this: degraded
U_DEGRADED = 0.10   # U_L2rel past this: degraded
# The noise ratio wc/classic expected by the benchmark is about Ma; beyond TOO_COARSE the wc
# start is barely quieter than the classic one: the discretisation error sets both.
TOO_COARSE = 0.5
# The order a second-order finite-volume scheme should show (Gauss linear, backward).
EXPECTED_ORDER = {"sonicLiquidFoam": 2.0, "rhoPimpleFoam": 2.0}
MAX_ORDER_FINDINGS = 8


class Finding:
    """One finding: a sentence made from the numbers, the measured value beside the expected
    one where theory gives one, and its caveat where one applies."""

    def __init__(self, measure, where, sentence, measured, expected=None, caveat=None):
        self.measure, self.where, self.sentence = measure, where, sentence
        self.measured, self.expected, self.caveat = measured, expected, caveat

    def json(self):
        return {"measure": self.measure, "where": self.where, "sentence": self.sentence,
                "value": jsonable(self.measured), "expected": jsonable(self.expected),
                "caveat": self.caveat}


def g4(v):
    """A number for a sentence: 4 significant digits (full precision stays in the files)."""
    return fmt(float(v)) if finite(v) else fmt(v)


def pct(v):
    if finite(v) and v == 0:
        return "0"
    return f"{100.0 * v:+.4g}%" if finite(v) else "nan"


def cells_text(n):
    return f"{fmt(n)}²" if finite(n) else "?"


def where_text(keys, values, solver=None):
    """'Ma=0.1, Re=inf, N=64' for the keys that mean something for the solver."""
    mine = relevant(keys, solver) if solver else keys
    return ", ".join(f"{KEY_SHORT.get(k, k)}={fmt_re(v) if k == 'reynolds' else fmt(v)}"
                     for k, v in zip(keys, values) if k in mine)


def noise_findings(study):
    others, groups = noise_groups(study)
    rows = []
    for key, runs in groups:
        solver, values = key[0], dict(zip(others, key[1:]))
        c = next((r for r in runs if r.p("initialState") == "classic" and r.ok), None)
        w = next((r for r in runs if r.p("initialState") == "wc" and r.ok), None)
        if not (c and w and finite(c.noise) and finite(w.noise) and c.noise > 0):
            continue
        rows.append((solver, values, c, w, w.noise / c.noise))
    found = []
    for solver, values, c, w, ratio in rows:
        ma, n = values.get("mach"), values.get("cells")
        re = values.get("reynolds")
        flow = "inviscid" if re is None else f"Re {fmt(re)}"
        at = f"At Mach {fmt(ma)}, {flow}" + (f", on {cells_text(n)}" if finite(n) else "")
        rest = [k for k in others if k not in ("mach", "reynolds", "cells")]
        extra = where_text(rest, [values[k] for k in rest], solver)
        if extra:
            at += f" ({extra})"
        if ratio < 1:
            verb = f"the weakly-compressible start cuts {solver}'s centre-pressure noise " \
                   f"{g4(1 / ratio)}x ({g4(c.noise)} to {g4(w.noise)})"
        else:
            verb = f"the weakly-compressible start does not cut {solver}'s centre-pressure " \
                   f"noise ({g4(c.noise)} classic, {g4(w.noise)} wc)"
        sentence = f"{at} {verb}: ratio wc/classic {g4(ratio)}"
        expected = ma if finite(ma) else None
        if expected is not None:
            sentence += (f"; the benchmark predicts about Ma = {g4(ma)} (classic O(Ma), "
                         "wc O(Ma²) or better).")
        else:
            sentence += "."
        caveat = None
        # The same comparison at the study's other resolutions, to show the trend.
        other = [(r[1].get("cells"), r[4]) for r in rows
                 if r[0] == solver and finite(r[1].get("cells")) and finite(n)
                 and r[1].get("cells") != n
                 and all(same_value(r[1].get(k), values.get(k)) for k in others if k != "cells")]
        finer_text = "; ".join(f"on {cells_text(m)} it is {g4(q)}" for m, q in sorted(other))
        if ratio > TOO_COARSE:
            caveat = (f"{cells_text(n) if finite(n) else 'This resolution'} is too coarse to show "
                      f"the headline: the wc start's noise ({g4(w.noise)}) is nearly the classic "
                      f"start's ({g4(c.noise)}), both set by the discretisation error rather "
                      "than by the initial state")
            caveat += f" ({finer_text})." if finer_text else "; refine the mesh to see the ratio fall."
        elif expected is not None and ratio > 1.5 * expected:
            caveat = ("The ratio is above Ma because the wc start's remaining noise is mostly "
                      "discretisation error, which falls as the mesh is refined"
                      + (f" ({finer_text})." if finer_text else "."))
        found.append(Finding("noise ratio",
                             f"{solver}, {where_text(others, [values[k] for k in others], solver)}",
                             sentence, ratio, expected, caveat))
    return found


def order_findings(study):
    orders = [o for o in study.orders if finite(o.get("order"))]
    found = []
    if len(orders) > MAX_ORDER_FINDINGS:
        # A long list would bury the headline: the velocity orders, the rest in the table.
        norm = "U_L2" if any(o.get("norm") == "U_L2" for o in orders) else orders[0].get("norm")
        orders = [o for o in orders if o.get("norm") == norm]
    for o in orders:
        solver, norm, order = o.get("solver"), o.get("norm"), o["order"]
        cells = o.get("cells") or []
        errors = o.get("errors") or []
        fixed = o.get("fixed") or {}
        label = order_label(o)
        span = ", ".join(fmt(c) for c in cells)
        sentence = (f"{solver}'s {norm} converges at observed order {g4(order)} over N = {span}"
                    + (f" ({label})" if label else "")) if order > 0 else (
            f"{solver}'s {norm} does not converge over N = {span}"
            + (f" ({label})" if label else "") + f": observed order {g4(order)}")
        expected = EXPECTED_ORDER.get(solver)
        sentence += (f"; a second-order scheme expects {g4(expected)}." if expected else ".")
        notes = []
        if order < 0 and len(errors) >= 2:
            notes.append(f"A negative order means the error grew under refinement "
                         f"({g4(errors[0])} at N = {fmt(cells[0])} to {g4(errors[-1])} at "
                         f"N = {fmt(cells[-1])})")
            if fixed.get("initialState") == "classic" or study_const(study, "initialState") == "classic":
                notes.append("with the classic start the error at the latest time is the "
                             "acoustic noise that start injects, O(Ma) on every mesh and damped "
                             "less on a finer one, not the discretisation error: read the wc "
                             "start's order")
            else:
                notes.append("the error at this time is not the discretisation error")
        ma = fixed.get("mach", study_const(study, "mach"))
        re = fixed.get("reynolds", study_const(study, "reynolds"))
        if finite(ma) and finite(re) and errors and finite(errors[-1]) and norm and \
                norm.startswith(("U_", "p_", "pMeanFree_", "omega_")):
            floor = ma * ma / re
            if abs(errors[-1]) < 5 * floor and (expected is None or order < expected - 0.5):
                notes.append(f"the finest error ({g4(errors[-1])}) is at the viscous floor, the "
                             f"analytic solution's own O(Ma²/Re) model error (Ma²/Re = "
                             f"{g4(floor)} here, docs/solution.md): it hides the solver's order")
        if len(cells) == 2:
            notes.append("from two resolutions: a slope between them, not a fit")
        caveat = "; ".join(notes)
        caveat = caveat[0].upper() + caveat[1:] + "." if caveat else None
        found.append(Finding("observed order", f"{solver}, {norm}" + (f", {label}" if label else ""),
                             sentence, order, expected, caveat))
    return found


def study_const(study, key):
    """The value of a key every run shares (None when runs differ or none has it)."""
    vals = distinct([r.p(key) for r in study.runs if key in r.params])
    return vals[0] if len(vals) == 1 else None


def ke_change(r):
    """(ke(t_end) - ke(0)) / ke(0) and the exact change F(t_end)^2 - 1, from the series."""
    if not r.has_series("ke"):
        return None, None
    ke, t = r.series["ke"], r.series["time"]
    if not (len(ke) and finite(ke[0]) and ke[0] > 0 and finite(ke[-1])):
        return None, None
    exact = None
    if r.has_series("ke_exact") and finite(r.series["ke_exact"][0]) and r.series["ke_exact"][0] > 0:
        exact = float(r.series["ke_exact"][-1] / r.series["ke_exact"][0] - 1)
    return float(ke[-1] / ke[0] - 1), exact


def ke_findings(study):
    found = []
    for (solver, re), runs in group_by([r for r in study.runs if r.ok],
                                        lambda r: (r.solver, r.p("reynolds"))):
        got = [(r, *ke_change(r)) for r in runs]
        got = [g for g in got if g[1] is not None]
        if not got:
            continue
        dev = [(g[1] - (g[2] or 0.0), g) for g in got]
        worst = max(dev, key=lambda d: abs(d[0]))[1]
        lo, hi = min(g[1] for g in got), max(g[1] for g in got)
        t_end = worst[0].series["time"][-1]
        exact = worst[2]
        flow = "inviscid" if re is None else f"Re {fmt(re)}"
        span = pct(lo) if len(got) == 1 or math.isclose(lo, hi) else f"{pct(lo)} to {pct(hi)}"
        sentence = (f"{solver}'s kinetic energy ({flow}) changes by {span} from its own t = 0 "
                    f"value to t = {fmt(float(t_end))} over its {len(got)} run(s)"
                    + (f"; the exact change is {pct(exact)}" if exact is not None else "")
                    + f"; the largest departure is {study.label(worst[0], solver=False)}.")
        caveat = None
        r0 = worst[0]
        if r0.has_series("ke_exact"):
            d0 = float(r0.series["ke"][0] / r0.series["ke_exact"][0] - 1)
            if abs(d0) > 1e-4:
                caveat = (f"At t = 0 the discrete energy is already {pct(d0)} off F²/4 "
                          "(the cells or particles hold averages or samples of the field, not "
                          "its exact integral): changes are measured from that value, not read "
                          "as a loss.")
        found.append(Finding("ke change", f"{solver}, Re={fmt_re(re)}", sentence,
                             worst[1], exact, caveat))
    return found


def classify(r):
    """'blown up', 'degraded' or 'accurate' (see the definitions), or 'not run'."""
    if r.status == "failed":
        return "blown up"
    if not r.ok:
        return "not run"
    change, exact = ke_change(r)
    u = r.last("U_L2rel")
    if change is not None and abs(change - (exact or 0.0)) > KE_DEGRADED:
        return "degraded"
    if finite(u) and u > U_DEGRADED:
        return "degraded"
    return "accurate"


def stability_findings(study):
    found = []
    for solver in study.solvers():
        rs = [r for r in study.runs if r.solver == solver]
        cls = {k: [r for r in rs if classify(r) == k]
               for k in ("accurate", "degraded", "blown up", "not run")}
        parts = [f"{len(v)} {k}" for k, v in cls.items() if v]
        sentence = f"Of {solver}'s {len(rs)} runs: " + ", ".join(parts)
        bits = []
        if cls["blown up"]:
            first = min(cls["blown up"], key=lambda r: num(r.failed_at)
                        if finite(r.failed_at) else math.inf)
            bits.append(f"the first blow-up at t = {fmt(first.failed_at)} "
                        f"({study.label(first, solver=False)})")
        if cls["degraded"]:
            worst = max(cls["degraded"], key=lambda r: abs((ke_change(r)[0] or 0.0)))
            ch = ke_change(worst)[0]
            bits.append(f"the worst degraded run ({study.label(worst, solver=False)}) changed its "
                        f"kinetic energy by {pct(ch)} with U_L2rel {g4(worst.last('U_L2rel'))}")
        sentence += ("; " + "; ".join(bits) if bits else "") + "."
        found.append(Finding("stability", f"{solver}: accurate runs of {len(rs)}", sentence,
                             len(cls["accurate"]), None, None))
    return found


def work_precision_findings(study):
    if "workPrecision" not in study.figures:
        return []
    pts = [r for r in study.runs if r.ok and finite(r.wall_s) and r.wall_s > 0
           and finite(r.last("U_L2")) and r.last("U_L2") > 0]
    if not pts:
        return []
    text = work_precision_winner(study, pts)
    return [Finding("work-precision", "U_L2 against wall time",
                    f"Work against precision (U_L2 at the latest time against wall time): {text}.",
                    None, None, "Wall times are of this machine and its load; errors are not.")]


# The findings, one generator per measure: a new measure (e.g. errors against a reference
# solution) is one more line here and its definition below.
FINDINGS = [noise_findings, order_findings, ke_findings, stability_findings,
            work_precision_findings]

DEFINITIONS = {
    "noise": "acoustic noise: the RMS over the written times of the centre-pressure error "
             "(p_c - p_c,exact) / (F²/2), p_c the pressure at the domain's centre (0.5, 0.5) and "
             "F²/2 the leading-order exact centre pressure (summary.json: acousticNoise).",
    "mean-free noise": "the same with each field's domain mean removed before the centre value "
                       "is compared (acousticNoiseMeanFree): a drifting mean pressure is a mass "
                       "or volume error, not sound.",
    "noise ratio": "noise of the weakly-compressible (wc) start over that of the classic start, "
                   "same solver and parameters otherwise. The benchmark expects about Ma: the "
                   "classic start injects O(Ma) noise, the wc start O(Ma²) or less "
                   "(docs/solution.md).",
    "observed order": "the least-squares slope of log(error) against log(h), h = 1/cells, at "
                      "the latest time: 2 means the error falls 4x when h halves.",
    "ke change": "(ke(t) - ke(0)) / ke(0): the kinetic energy per unit mass sum(rho u²/2 V) / "
                 "sum(rho V) relative to the run's own value at t = 0; exact: F(t)² - 1 = "
                 "exp(-16 π² t / Re) - 1, zero inviscid.",
    "stability": f"blown up: the run stopped (NaN/Inf, or a density outside its band); degraded: "
                 f"it finished but its kinetic-energy change departs from the exact one by more "
                 f"than {KE_DEGRADED:.0%} or its U_L2rel exceeds {U_DEGRADED:.0%} at the latest "
                 "time; accurate: neither.",
    "work-precision": "which solver reaches a given U_L2 in less wall time, at the smallest "
                      "error every solver reaches.",
    "U_L2rel": "the L2 velocity error divided by the L2 norm of the exact velocity.",
    "viscous floor": "in a viscous run the analytic solution itself is exact only to "
                     "O(Ma²/Re) (docs/solution.md, Validity): errors cannot converge below it.",
}
# The figures' own measures, defined when the figure is shown.
FIGURE_MEASURES = {"centrePressure": ["noise", "mean-free noise", "noise ratio"],
                   "ke": ["ke change"], "convergence": ["observed order"],
                   "workPrecision": ["work-precision"], "stability": ["stability", "U_L2rel"],
                   "contours": []}


def key_findings(study, sections):
    found = []
    for make in FINDINGS:
        found += make(study)
    return found


def definitions(study, findings, sections):
    """(term, text) for every measure the findings and the figures show, norms included."""
    terms = []
    for f in findings:
        if f.measure not in terms:
            terms.append(f.measure)
        if f.caveat and "viscous floor" in f.caveat and "viscous floor" not in terms:
            terms.append("viscous floor")
    for sec in sections:
        for t in FIGURE_MEASURES.get(sec.name, []):
            if t not in terms:
                terms.append(t)
    out = [(t, DEFINITIONS[t]) for t in terms if t in DEFINITIONS]
    if "convergence" in study.figures or any(f.measure == "observed order" for f in findings):
        out += [(n["name"], n.get("meaning") or "") for n in study.order_norms]
    return out


NO_FINDINGS = "No findings: the study has no runs to report on."


def findings_table(findings):
    t = Table(["measure", "where", "measured", "expected"])
    for f in findings:
        t.add(f.measure, f.where, f.measured, f.expected)
    return t


def made_by(study):
    return (f"Made by `{study.command_line()}` from the study run by `{study.command}`.")


def md_findings(study, findings, sections):
    if not findings:
        return [f"*{NO_FINDINGS}*", ""]
    out = []
    for n, f in enumerate(findings, 1):
        out.append(f"{n}. {f.sentence}" + (f" *Caveat: {f.caveat}*" if f.caveat else ""))
    out += ["", "### Definitions", ""]
    out += [f"- **{t}**: {d}" for t, d in definitions(study, findings, sections)]
    out += ["", "### The findings in numbers", "", findings_table(findings).markdown(), ""]
    return out


def write_markdown(study, findings, sections):
    out = [f"# {study.title}", "",
           f"Study `{study.name}`, run by `{study.command}`; report by `{study.command_line()}`.",
           "", "## Key findings", ""] + md_findings(study, findings, sections)
    for sec in sections:
        out += [f"## {sec.title}", ""]
        if sec.file:
            out += [f"![{sec.name}]({sec.file})", ""]
        if sec.note:
            out += [f"*{sec.note}*", ""]
        if sec.table is not None and sec.table.rows:
            out += [sec.table.markdown(), ""]
        out += [made_by(study), ""]
    atomic_write(os.path.join(study.out, "report.md"), "\n".join(out))


CSS = """body{font-family:system-ui,sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;
color:#222;line-height:1.45}h1{font-size:1.6em}h2{border-bottom:1px solid #ddd;padding-bottom:.2em;
margin-top:2em}table{border-collapse:collapse;margin:.8em 0;font-size:.88em}
th,td{border:1px solid #ccc;padding:.25em .6em;text-align:left}th{background:#f2f2f2}
td.n{text-align:right;font-variant-numeric:tabular-nums}
tr:nth-child(even) td{background:#fafafa}img{max-width:100%;border:1px solid #eee}
code{background:#f4f4f4;padding:0 .25em}.note{color:#a15c00;font-style:italic}
.made{color:#666;font-size:.85em}ol.findings li{margin:.5em 0}
.caveat{color:#7a4a00}.caveat b{font-weight:600}dl.defs dt{font-weight:600;margin-top:.4em}
dl.defs dd{margin-left:1.5em}"""


def html_findings(study, findings, sections):
    e = html.escape
    if not findings:
        return [f"<p class=\"note\">{NO_FINDINGS}</p>"]
    out = ["<ol class=\"findings\" id=\"findings\">"]
    for f in findings:
        cav = f"<br><span class=\"caveat\"><b>Caveat:</b> {e(f.caveat)}</span>" if f.caveat else ""
        out.append(f"<li>{e(f.sentence)}{cav}</li>")
    out.append("</ol><h3>Definitions</h3><dl class=\"defs\">")
    out += [f"<dt>{e(t)}</dt><dd>{e(d)}</dd>" for t, d in definitions(study, findings, sections)]
    out += ["</dl>", "<h3>The findings in numbers</h3>", findings_table(findings).html()]
    return out


def write_html(study, findings, sections):
    e = html.escape
    out = ["<!DOCTYPE html>", "<html lang=\"en\"><head><meta charset=\"utf-8\">",
           f"<title>{e(study.title)}</title><style>{CSS}</style></head><body>",
           f"<h1>{e(study.title)}</h1>",
           f"<p>Study <code>{e(study.name)}</code>, run by <code>{e(study.command)}</code>; "
           f"report by <code>{e(study.command_line())}</code>.</p>",
           "<h2>Key findings</h2>"] + html_findings(study, findings, sections)
    for sec in sections:
        out.append(f"<h2>{e(sec.title)}</h2>")
        if sec.file:
            with open(os.path.join(study.out, sec.file), "rb") as f:
                b64 = base64.b64encode(f.read()).decode("ascii")
            out.append(f"<img alt=\"{e(sec.name)}\" src=\"data:image/png;base64,{b64}\">")
        if sec.note:
            out.append(f"<p class=\"note\">{e(sec.note)}</p>")
        if sec.table is not None and sec.table.rows:
            out.append(sec.table.html())
        out.append(f"<p class=\"made\">Made by <code>{e(study.command_line())}</code> from the "
                   f"study run by <code>{e(study.command)}</code>.</p>")
    out.append("</body></html>")
    atomic_write(os.path.join(study.out, "index.html"), "\n".join(out) + "\n")


def write_summary(study, findings, sections):
    doc = {"study": study.name, "command": study.command, "reportCommand": study.command_line(),
           "keyFindings": [f.json() for f in findings],
           "definitions": [{"term": t, "text": d} for t, d in
                           definitions(study, findings, sections)],
           "figures": []}
    for sec in sections:
        t = sec.table.json() if sec.table is not None else {"columns": [], "rows": []}
        doc["figures"].append({"name": sec.name, "file": sec.file, "title": sec.title,
                               "columns": t["columns"], "rows": t["rows"], "note": sec.note})
    atomic_write(os.path.join(study.out, "summary.json"),
                 json.dumps(doc, indent=2, allow_nan=False) + "\n")


def main(argv):
    if len(argv) != 3:
        print("report.py: error: usage: report.py STUDY_DIR OUT_DIR", file=sys.stderr)
        return 2
    study_arg, out_dir = argv[1], argv[2]
    try:
        study = Study(study_arg, out_dir)
        os.makedirs(os.path.join(out_dir, "figures"), exist_ok=True)
        sections, broken = [], []
        for name in study.figures:
            sec = Section(name)
            if name not in RENDER:
                sec.note = f"Unknown figure \"{name}\": not rendered."
                print(f"report.py: warning: unknown figure \"{name}\"", file=sys.stderr)
            else:
                try:
                    RENDER[name](study, sec)
                except InputError:
                    raise
                except Exception as bug:  # a bug in one figure must not lose the whole report
                    traceback.print_exc()
                    plt.close("all")
                    sec.file, sec.note = None, f"Figure failed to render: {bug!r}."
                    broken.append(name)
            if sec.file is None:
                # A figure skipped now must not leave an earlier run's PNG behind.
                stale = os.path.join(out_dir, "figures", name + ".png")
                if name in RENDER and os.path.exists(stale):
                    os.unlink(stale)
            sections.append(sec)
        findings = key_findings(study, sections)
        write_markdown(study, findings, sections)
        write_html(study, findings, sections)
        write_summary(study, findings, sections)
    except InputError as err:
        print(f"report.py: error: {err}", file=sys.stderr)
        return INPUT_ERROR
    if broken:
        print(f"report.py: error: figures failed to render: {', '.join(broken)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
