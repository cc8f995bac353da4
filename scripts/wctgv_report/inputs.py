"""The study's files: summary.json (its runs, orders and norms), results.csv (each run's time
series) and the contour data `wctgv report` writes into OUT_DIR/data/."""
import csv
import json
import os

import numpy as np

from .formatting import KEY_SHORT, fmt, fmt_re
from .values import to_float

INPUT_ERROR = 3


class InputError(Exception):
    def __init__(self, path, what):
        super().__init__(f"{path}: {what}")


def read_json_object(path):
    """The JSON object in the file; InputError naming it otherwise (FileNotFoundError passes)."""
    try:
        with open(path, encoding="utf-8") as f:
            s = json.load(f)
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise InputError(path, f"expected valid JSON ({e})")
    if not isinstance(s, dict):
        raise InputError(path, "expected a JSON object")
    return s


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
        # The run's results files, relative to the study (summary.json): errors.csv, and
        # centre.csv, the centre pressure at every time step (null where the run wrote none).
        for key in ("errorsCsv", "centreCsv"):
            if d.get(key) is not None and not isinstance(d[key], str):
                raise InputError(path, f"{where}: expected \"{key}\" to be a path or null")
        self.errors_csv, self.centre_csv = d.get("errorsCsv"), d.get("centreCsv")
        # From the errors' summary.json beside errors.csv (read_errors_summary): the noise of
        # the history and of the written times, and the history's spectrum.
        self.noise_from = None        # "history" | "writes" | None (no errors summary)
        self.noise_sampled = self.noise_sampled_mf = None
        self._noise_history = (None, None)
        self.spectrum = None          # {"peaks": [...], "acousticModes": [...]} or None
        self.history = None           # centre.csv's columns as arrays, or None
        latest = d.get("latest")
        self.latest = latest if isinstance(latest, dict) else {}
        # The parameters the run's solver reads (the study asks its runner); None from a study
        # written before summary.json listed them: then every parameter counts.
        reads = d.get("reads")
        if reads is not None and not (isinstance(reads, list) and
                                      all(isinstance(k, str) for k in reads)):
            raise InputError(path, f"{where}: expected \"reads\" to be a list of parameter names")
        self.reads = None if reads is None else set(reads)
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

    @property
    def noise_history(self):
        """(total, mean-free) acoustic noise from the per-step history, or (None, None)."""
        return self._noise_history

    @property
    def noise_writes(self):
        """(total, mean-free) acoustic noise over the written times alone."""
        if self.noise_sampled is not None or self.noise_from == "writes":
            return self.noise_sampled, self.noise_sampled_mf
        # A study from before the histories: its noise was the written times'.
        return (self.noise, self.noise_mf) if self.noise_from is None else (None, None)

    def has_series(self, col):
        s = self.series.get(col)
        return s is not None and "time" in self.series and np.isfinite(s).any()


class Study:
    def __init__(self, study_dir, out_dir):
        self.dir, self.out = study_dir, out_dir  # as given: the report quotes the command
        path = os.path.join(study_dir, "summary.json")
        try:
            s = read_json_object(path)
        except FileNotFoundError:
            raise InputError(path, "expected the study's summary.json (run `wctgv study` first)")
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
        self.reads = {}  # solver -> the parameters any of its runs reads (None: not listed)
        for r in self.runs:
            if r.reads is None or self.reads.get(r.solver, set()) is None:
                self.reads[r.solver] = None
            else:
                self.reads[r.solver] = self.reads.get(r.solver, set()) | r.reads
        self._read_results()
        for r in self.runs:
            read_errors_summary(self.dir, r)
            if r.centre_csv is not None:
                r.history = read_centre_csv(os.path.join(self.dir, r.centre_csv))
        self.checks = read_checks(out_dir)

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
        keys = self.relevant(self.vary if keys is None else keys, run.solver)
        parts = [run.solver] if solver else []
        for k in keys:
            v = run.p(k)
            if k == "initialState":
                parts.append(fmt(v))
            elif k == "reynolds":
                parts.append(f"Re={fmt_re(v)}")
            else:
                # A block's key (sph.courant) can only be the block's where the solver reads
                # no top-level key of that name: drop the prefix.
                name = k
                block, _, rest = k.partition(".")
                mine = self.reads.get(run.solver)
                if rest and mine is not None and rest not in mine:
                    name = rest
                parts.append(f"{KEY_SHORT.get(k, name)}={fmt(v)}")
        # Nothing varied to tell runs apart: the case name does (unless the caller wants "").
        return " ".join(parts) if parts or not fallback else run.case

    def relevant(self, keys, solver):
        """The keys that mean something for this solver: those its runs read (summary.json)."""
        mine = self.reads.get(solver)
        return list(keys) if mine is None else [k for k in keys if k in mine]

    def solvers(self, runs=None):
        out = []
        for r in (self.runs if runs is None else runs):
            if r.solver not in out:
                out.append(r.solver)
        return out

    def command_line(self):
        return f"wctgv report {self.dir}"



CENTRE_COLUMNS = ["time", "pCentre", "pMean", "pCentreExact"]


def read_centre_csv(path):
    """centre.csv (docs/usage.md): its four columns as arrays, a row per time step."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except FileNotFoundError:
        raise InputError(path, "expected the run's centre-pressure history named in the "
                               "study's summary.json (centreCsv)")
    except (UnicodeDecodeError, csv.Error) as e:
        raise InputError(path, f"expected CSV ({e})")
    if not rows or rows[0] != CENTRE_COLUMNS:
        raise InputError(path, f"line 1: expected the header {','.join(CENTRE_COLUMNS)}, got "
                               f"{','.join(rows[0]) if rows else 'an empty file'}")
    values = []
    for line, row in enumerate(rows[1:], 2):
        if len(row) != len(CENTRE_COLUMNS):
            raise InputError(path, f"line {line}: expected {len(CENTRE_COLUMNS)} values, got "
                                   f"{len(row)}")
        try:
            values.append([float(v) for v in row])
        except ValueError:
            raise InputError(path, f"line {line}: expected numbers, got {','.join(row)!r}")
    if len(values) < 2:
        raise InputError(path, f"expected a row per time step, got {len(values)} row(s)")
    table = np.array(values)
    return {c: table[:, i] for i, c in enumerate(CENTRE_COLUMNS)}


def read_errors_summary(study_dir, run):
    """The errors' summary.json beside a run's errors.csv, where the run has one: the noise of
    the written times (acousticNoiseSampled), where the noise is from (acousticNoiseFrom) and
    the history's spectrum (centreSpectrum)."""
    if not run.errors_csv:
        return
    path = os.path.join(study_dir, os.path.dirname(run.errors_csv), "summary.json")
    if not os.path.exists(path):
        return  # not run, or a study copied without its cases: the study's numbers only
    s = read_json_object(path)
    source = s.get("acousticNoiseFrom")
    if source not in (None, "history", "writes"):
        raise InputError(path, f"expected \"acousticNoiseFrom\" history or writes, got {source!r}")
    run.noise_from = source
    if source == "history":
        run._noise_history = (s.get("acousticNoise"), s.get("acousticNoiseMeanFree"))
    run.noise_sampled = s.get("acousticNoiseSampled")
    run.noise_sampled_mf = s.get("acousticNoiseSampledMeanFree")
    spectrum = s.get("centreSpectrum")
    if spectrum is None:
        return
    ok = isinstance(spectrum, dict)
    for key, fields in (("peaks", ("frequency", "amplitude")),
                        ("acousticModes", ("k", "frequency"))):
        items = spectrum.get(key) if ok else None
        ok = ok and isinstance(items, list) and all(
            isinstance(x, dict) and all(f in x for f in fields) for x in items)
    if not ok:
        raise InputError(path, "expected \"centreSpectrum\" to hold \"peaks\" [{frequency, "
                               "amplitude}] and \"acousticModes\" [{k, frequency}]")
    run.spectrum = spectrum


def read_contours(study):
    data = os.path.join(study.out, "data")
    path = os.path.join(data, "contours.json")
    if not os.path.exists(path):
        return None
    meta = read_json_object(path)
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


CHECK_KEYS = {"name": str, "measure": str, "bound": str, "passed": bool, "message": str,
              "groups": list, "where": dict}


def read_checks(out_dir):
    """The study's expectations as `wctgv report` checked them (OUT_DIR/data/checks.json, from
    src/study/expect.cpp), or None where they were not checked (report.py run alone)."""
    path = os.path.join(out_dir, "data", "checks.json")
    if not os.path.exists(path):
        return None
    s = read_json_object(path)
    checks = s.get("checks")
    if not isinstance(checks, list):
        raise InputError(path, "expected a list \"checks\"")
    for i, c in enumerate(checks):
        bad = [k for k, t in CHECK_KEYS.items() if not isinstance(c, dict) or
               not isinstance(c.get(k), t)]
        if bad:
            raise InputError(path, f"checks[{i}]: expected \"{bad[0]}\" "
                                   f"({CHECK_KEYS[bad[0]].__name__})")
        for g in c["groups"]:
            if not (isinstance(g, dict) and isinstance(g.get("solver"), str) and
                    isinstance(g.get("passed"), bool) and isinstance(g.get("runs"), list)):
                raise InputError(path, f"checks[{i}]: expected groups of solver, runs, value, "
                                       "passed")
    return checks
