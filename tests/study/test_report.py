#!/usr/bin/env python3
"""scripts/report.py on a small study output (no solver runs): the html embeds every figure and
the findings, the findings' sentences carry the numbers they were made from with their caveats
and expected values, and the stability classes tell blown-up, degraded and accurate runs apart.

The inputs are those a real `wctgv study` wrote (data/report-study/: summary.json, results.csv
and the report's contours.json, from study.spec), with the numbers each test needs put into
them, so that they keep the study's shape. Given WCTGV, a tiny SPH-only study is run and its
files are compared with the fixture's shape: a change of what the study writes fails here until
the fixture is made again:

    WM_PROJECT_DIR=/usr/share/openfoam wctgv study tests/study/data/report-study/study.spec /tmp/s
    wctgv report /tmp/s
    cp /tmp/s/summary.json /tmp/s/results.csv /tmp/s/report/data/contours.json \
       tests/study/data/report-study/

Given WCTGV, a real study of both solvers, both starts and two Mach numbers (HistoryStudyTest,
about 10 s) checks the figures drawn from each run's centre pressure at every time step.

    test_report.py REPORT_PY [WCTGV]        (CTest: study.report)
"""
import copy
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

REPORT_PY = None
WCTGV = None
PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
FIXTURE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "report-study")
# Drawn where runs have a centre-pressure history; the synthetic study's runs have none.
HISTORY_FIGURES = ["centreSpectrum"]
# The report's figures, as its own list (scripts/wctgv_report/figures/figures.txt) names them:
# every one the synthetic study can draw. Read once REPORT_PY is known (main).
FIGURES = []


def report_figures():
    """figures.txt's names, through the report's own module."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(REPORT_PY)))
    from wctgv_report.figures import FIGURES as listed
    return [n for n in listed if n not in HISTORY_FIGURES]


def read_fixture():
    with open(os.path.join(FIXTURE, "summary.json"), encoding="utf-8") as f:
        summary = json.load(f)
    with open(os.path.join(FIXTURE, "results.csv"), newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        header, rows = reader.fieldnames, list(reader)
    with open(os.path.join(FIXTURE, "contours.json"), encoding="utf-8") as f:
        contours = json.load(f)
    return summary, header, rows, contours


def series(noise, ke_end, u_rel, n=11, end=1.0, ke0=0.25):
    """A run's time series: a centre-pressure error of RMS `noise`, kinetic energy going from
    ke0 to ke0 * (1 + ke_end) linearly, U_L2rel u_rel at the end."""
    rows = []
    for i in range(n):
        t = end * i / (n - 1)
        e = 0.0 if i == 0 else noise * math.sqrt(n / (n - 1)) * (1 if i % 2 else -1)
        ke = ke0 * (1 + ke_end * i / (n - 1))
        rows.append({"time": t, "U_L2": u_rel * 0.7 * i / (n - 1),
                     "U_L2rel": u_rel * i / (n - 1), "p_L2": 1e-4, "ke": ke,
                     "ke_exact": 0.25, "ke_relerr": ke / 0.25 - 1, "pCentre": 0.5 * (1 + e),
                     "pCentre_exact": 0.5, "pCentre_relerr": e})
    return rows


# (solver, cells, init) -> (noise, ke change, U_L2rel, status): two solvers at the fixture's
# 16^2 and 24^2, classic and wc, Mach 0.1.
PLAN = {("sonicLiquidFoam", 16, "classic"): (0.0143, -0.001, 0.002, "ok"),
        ("sonicLiquidFoam", 16, "wc"): (0.0111, -0.001, 0.001, "ok"),
        ("sonicLiquidFoam", 24, "classic"): (0.0110, -0.001, 0.004, "ok"),
        ("sonicLiquidFoam", 24, "wc"): (0.0011, -0.001, 0.0003, "ok"),
        ("sph", 16, "classic"): (0.02, -0.97, 0.5, "ok"),       # lost 97%: degraded
        ("sph", 16, "wc"): (0.02, -0.01, 0.02, "failed"),       # blew up
        ("sph", 24, "classic"): (0.008, -0.002, 0.01, "ok"),
        ("sph", 24, "wc"): (0.002, -0.002, 0.005, "ok")}
# (solver, initialState, norm) -> (order, errors at 16 and 24)
ORDERS = {("sonicLiquidFoam", "classic", "U_L2"): (-0.97, [5.18e-4, 1.014e-3]),
          ("sonicLiquidFoam", "wc", "U_L2"): (0.55, [4.97e-4, 2.83e-4]),
          ("sph", "wc", "U_L2"): (1.5, [1e-2, 3.5e-3])}


class Synthetic:
    """The fixture study with the numbers of PLAN and ORDERS (and, given `external`, the SPH runs
    once more under that solver name, as the `external` runner labels a code's runs)."""

    def __init__(self, root, plan=PLAN, orders=ORDERS, external=None):
        self.dir = os.path.join(root, "s")
        os.makedirs(self.dir)
        summary, header, fixture_rows, contours = read_fixture()
        by_run = {}
        for row in fixture_rows:
            by_run.setdefault((row["case"], row["solver"]), []).append(row)
        template = {(r["solver"], r["params"]["cells"], r["params"]["initialState"]): r
                    for r in summary["runs"]}
        runs, results = [], []
        plan = dict(plan)
        if external:
            for (solver, cells, init), v in list(plan.items()):
                if solver == "sph":
                    plan[(external, cells, init)] = v
        for (solver, cells, init), (noise, ke_end, u_rel, status) in plan.items():
            base = template[("sph" if solver == external else solver, cells, init)]
            run = copy.deepcopy(base)
            rows = series(noise, ke_end, u_rel, n=6 if status == "failed" else 11)
            old = by_run[(base["case"], base["solver"])]
            for i, r in enumerate(rows):
                row = dict(old[min(i, len(old) - 1)])  # every column the study writes
                row.update({k: repr(v) for k, v in r.items()})
                row.update({"solver": solver, "status": status, "wall_s": repr(cells / 8.0),
                            "cpu_s": repr(cells / 8.0)})
                results.append(row)
            run.update({"solver": solver, "status": status,
                        "message": "NaN in rho" if status == "failed" else "",
                        "failedAt": 0.5 if status == "failed" else None,
                        "reachedTime": rows[-1]["time"], "wall_s": cells / 8.0,
                        "cpu_s": cells / 8.0, "acousticNoise": noise,
                        "acousticNoiseMeanFree": noise,
                        "centreCsv": None})  # no history: the written times' noise
            run["latest"].update(rows[-1])
            if solver == external:
                # What an external code reads: the scene, its own block, not SPH's.
                run["reads"] = [k for k in run["reads"] if not k.startswith("sph.")] + [
                    k for k in run["params"] if k.startswith("external.")]
            runs.append(run)
        kept = []
        for o in summary["orders"]:
            got = orders.get((o["solver"], o["fixed"].get("initialState"), o["norm"]))
            if got:
                kept.append(dict(o, order=got[0], errors=got[1]))
        summary.update({"title": "Synthetic study", "figures": FIGURES + HISTORY_FIGURES,
                        "runs": runs,
                        "orders": kept})
        with open(os.path.join(self.dir, "summary.json"), "w") as f:
            json.dump(summary, f)
        with open(os.path.join(self.dir, "results.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, header)
            w.writeheader()
            w.writerows(results)
        data = os.path.join(self.dir, "report", "data")
        os.makedirs(data)
        n = contours["cells"]
        solvers = ["sonicLiquidFoam", "sph"] + ([external] if external else [])
        with open(os.path.join(data, "contours.json"), "w") as f:
            json.dump(dict(contours, solvers=solvers), f)
        with open(os.path.join(data, contours["file"]), "w") as f:
            f.write(",".join(["x", "y", "p_exact", "omega_exact"] +
                             [f"{q}_{s}" for s in solvers for q in ("p", "omega")]) + "\n")
            for j in range(n):
                for i in range(n):
                    x, y = (i + 0.5) / n, (j + 0.5) / n
                    p = (math.cos(4 * math.pi * x) + math.cos(4 * math.pi * y)) / 4
                    w = 4 * math.pi * math.sin(2 * math.pi * x) * math.sin(2 * math.pi * y)
                    # SPH's pressure carries a mean offset of 0.3: the map must not show it.
                    values = [x, y, p, w, p * 1.001, w * 0.999, p + 0.3, w * 0.98]
                    if external:
                        values += [p * 0.99, w * 0.97]
                    f.write(",".join(repr(v) for v in values) + "\n")


def render(study):
    out = os.path.join(study.dir, "report")
    proc = subprocess.run([PYTHON, REPORT_PY, study.dir, out], capture_output=True, text=True)
    with open(os.path.join(out, "index.html"), encoding="utf-8") as f:
        html = f.read()
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        summary = json.load(f)
    return proc, html, summary


class ReportTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        cls.study = Synthetic(cls.tmp)
        cls.proc, cls.html, cls.summary = render(cls.study)
        cls.findings = cls.summary["keyFindings"]

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def finding(self, measure, where_part):
        got = [f for f in self.findings if f["measure"] == measure and where_part in f["where"]]
        self.assertEqual(len(got), 1, (measure, where_part, [f["where"] for f in self.findings]))
        return got[0]

    def test_renders(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)

    def test_html_embeds_every_figure_and_the_findings(self):
        for name in FIGURES:
            self.assertRegex(self.html, f'<img alt="{name}" src="data:image/png;base64,[A-Za-z0-9+/]{{1000}}')
        self.assertIn('<ol class="findings" id="findings">', self.html)
        self.assertIn("<h3>Definitions</h3>", self.html)
        for f in self.findings:
            self.assertIn(f["sentence"].replace("'", "&#x27;"), self.html)

    def test_noise_sentence_from_the_numbers(self):
        # One sentence covers a solver across its resolutions; its value is the finest's.
        f = self.finding("noise ratio", "sonicLiquidFoam, Ma=0.1, Re=100")
        self.assertEqual(f["where"], "sonicLiquidFoam, Ma=0.1, Re=100")
        self.assertAlmostEqual(f["value"], 0.0011 / 0.0110, places=12)
        self.assertEqual(f["expected"], 0.1)  # the benchmark: about Ma
        self.assertIn("At Mach 0.1, Re 100, the weakly-compressible start cuts sonicLiquidFoam's "
                      "centre-pressure noise 1.288x on 16² (0.0143 to 0.0111) and 10x on 24² "
                      "(0.011 to 0.0011): ratio wc/classic 0.7762 on 16² and 0.1 on 24²",
                      f["sentence"])
        self.assertIn("predicts about Ma = 0.1", f["sentence"])
        self.assertEqual(len([x for x in self.findings if x["measure"] == "noise ratio"]), 2)

    def test_without_a_history_the_noise_is_the_written_times(self):
        f = self.finding("noise ratio", "sonicLiquidFoam, Ma=0.1, Re=100")
        self.assertIn("on 24²: ratio wc/classic 0.7762 on 16² and 0.1 on 24² from the written "
                      "times alone (no per-step history)", f["sentence"].replace(" (0.011 to 0.0011)", ""))
        fig = next(x for x in self.summary["figures"] if x["name"] == "centrePressure")
        col = {c: i for i, c in enumerate(fig["columns"])}
        row = next(r for r in fig["rows"] if r[col["solver"]] == "sonicLiquidFoam" and
                   r[col["N"]] == 24)
        self.assertEqual(row[col["noise from"]], "writes")
        self.assertIsNone(row[col["noise classic"]])
        self.assertEqual(row[col["written-times noise classic"]], 0.0110)
        self.assertEqual(row[col["written-times noise wc"]], 0.0011)
        self.assertIn("no per-step history, drawn from the written times alone", fig["note"])
        spectrum = next(x for x in self.summary["figures"] if x["name"] == "centreSpectrum")
        self.assertIsNone(spectrum["file"])
        self.assertIn("No ok run with a centre-pressure history", spectrum["note"])

    def test_coarse_resolution_has_its_caveat(self):
        f = self.finding("noise ratio", "sonicLiquidFoam, Ma=0.1, Re=100")
        self.assertIn("0.7762", f["sentence"])  # 4 significant digits
        self.assertEqual(f["caveat"], "16² is too coarse to show the headline: the wc start's "
                                      "noise is nearly the classic start's, both set by the "
                                      "discretisation error rather than by the initial state.")
        sph = self.finding("noise ratio", "sph, Ma=0.1")  # 24² alone: its 16² wc run blew up
        self.assertAlmostEqual(sph["value"], 0.002 / 0.008, places=12)
        self.assertIn("noise 4x on 24² (0.008 to 0.002): ratio wc/classic 0.25 from",
                      sph["sentence"])
        self.assertEqual(sph["caveat"], "The ratio is above Ma because the wc start's remaining "
                                        "noise is mostly discretisation error, which falls as the "
                                        "mesh is refined.")

    def test_negative_order_explained(self):
        f = self.finding("observed order", "initialState=classic")
        self.assertEqual(f["value"], -0.97)
        self.assertEqual(f["expected"], 2.0)
        self.assertIn("does not converge", f["sentence"])
        self.assertIn("negative order means the error grew", f["caveat"])
        self.assertIn("acoustic noise", f["caveat"])

    def test_viscous_floor(self):
        f = self.finding("observed order", "sonicLiquidFoam, U_L2, initialState=wc")
        self.assertIn("viscous floor", f["caveat"])
        self.assertIn("Ma²/Re = 0.0001", f["caveat"])
        sph = self.finding("observed order", "sph")
        self.assertIsNone(sph["expected"])
        self.assertNotIn("viscous floor", sph["caveat"])  # 3.5e-3 is far above 1e-4

    def test_stability_classes(self):
        f = self.finding("stability", "sph")
        self.assertIn("2 accurate, 1 degraded, 1 blown up", f["sentence"])
        self.assertIn("first blow-up at t = 0.5", f["sentence"])
        self.assertIn("-97%", f["sentence"])
        self.assertIn("4 accurate", self.finding("stability", "sonicLiquidFoam")["sentence"])
        self.assertEqual(f["value"], 2)  # accurate runs
        table = next(x for x in self.summary["figures"] if x["name"] == "stability")
        cls = {(r[0], r[1]): r[table["columns"].index("class")] for r in table["rows"]}
        self.assertEqual(cls[("cells-16_initialState-classic", "sph")], "degraded")
        self.assertEqual(cls[("cells-16_initialState-wc", "sph")], "blown up")
        self.assertEqual(cls[("cells-24_initialState-wc", "sph")], "accurate")

    def test_ke_relative_to_t0(self):
        f = self.finding("ke change", "sonicLiquidFoam")
        self.assertAlmostEqual(f["value"], -0.001, places=9)
        self.assertEqual(f["expected"], 0.0)  # ke_exact constant in the synthetic series

    def test_definitions_of_every_measure_shown(self):
        terms = {d["term"] for d in self.summary["definitions"]}
        for t in ("noise", "mean-free noise", "noise ratio", "observed order", "ke change",
                  "stability", "viscous floor", "U_L2", "p_L2"):
            self.assertIn(t, terms)

    def test_work_precision_says_where_a_solver_stops_converging(self):
        f = self.finding("work-precision", "U_L2")
        # The classic sonicLiquidFoam runs: U_L2 0.0014 on 16^2, 0.0028 on 24^2.
        self.assertIn("sonicLiquidFoam (classic) stops converging past N = 16 (U_L2 0.0014 at "
                      "N = 16, 0.0028 at N = 24)", f["sentence"])

    def test_contours_mean_free_pressure(self):
        table = next(x for x in self.summary["figures"] if x["name"] == "contours")
        rows = {(r[0], r[1]): r for r in table["rows"]}
        # SPH's 0.3 offset is removed: its mean-free error is zero to round-off.
        self.assertLess(rows[("sph", "p - mean(p)")][2], 1e-12)
        self.assertGreater(rows[("sonicLiquidFoam", "p - mean(p)")][2], 1e-5)


class ExternalSolverTest(unittest.TestCase):
    """A third solver with a name the report has never seen (as the external runner labels a
    code's runs): every figure draws it, the findings name and compare it."""
    NAME = "pysph-wcsph"

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        cls.study = Synthetic(cls.tmp, external=cls.NAME)
        cls.proc, cls.html, cls.summary = render(cls.study)
        cls.findings = cls.summary["keyFindings"]

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def test_every_figure_renders_and_tabulates_it(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        for name in FIGURES:
            self.assertRegex(self.html, f'<img alt="{name}" src="data:image/png;base64,')
        for fig in self.summary["figures"]:
            if fig["name"] in ["convergence"] + HISTORY_FIGURES:
                continue  # no orders of the external code in the fixture; no history
            col = fig["columns"].index("solver")
            self.assertIn(self.NAME, [r[col] for r in fig["rows"]], fig["name"])

    def test_findings_name_it(self):
        stab = [f for f in self.findings if f["measure"] == "stability" and
                f["where"].startswith(self.NAME)]
        self.assertEqual(len(stab), 1)
        self.assertIn(f"Of {self.NAME}'s 4 runs: 2 accurate, 1 degraded, 1 blown up",
                      stab[0]["sentence"])
        noise = [f for f in self.findings if f["measure"] == "noise ratio" and
                 f["where"] == f"{self.NAME}, Ma=0.1, Re=100"]
        self.assertEqual(len(noise), 1)
        self.assertIn(f"cuts {self.NAME}'s centre-pressure noise 4x on 24² (0.008 to 0.002)",
                      noise[0]["sentence"])
        wp = [f for f in self.findings if f["measure"] == "work-precision"]
        self.assertEqual(len(wp), 1)
        self.assertIn(f"{self.NAME} ", wp[0]["sentence"])

    def test_its_labels_keep_only_the_keys_it_reads(self):
        sys.path.insert(0, os.path.dirname(os.path.abspath(REPORT_PY)))
        from wctgv_report.inputs import Study
        study = Study(self.study.dir, os.path.join(self.tmp, "unused"))
        keys = ["sph.delta", "external.label", "courant", "cells"]
        self.assertEqual(study.relevant(keys, self.NAME), ["external.label", "cells"])
        self.assertEqual(study.relevant(keys, "sph"), ["sph.delta", "cells"])
        self.assertEqual(study.relevant(keys, "sonicLiquidFoam"), ["courant", "cells"])


class WorkPrecisionTest(unittest.TestCase):
    """Issue 24's example: on a Re 100 study against the spectral reference the finding said
    "sph is faster at U_L2 <= 0.000467 (sonicLiquidFoam 16.75 s, sph 7.836 s)", taking OpenFOAM's
    64^2 run because its 32^2 run (5.7e-4) is just above the level, while OpenFOAM's own curve
    reaches 4.67e-4 at about 4 s."""

    def setUp(self):
        sys.path.insert(0, os.path.dirname(os.path.abspath(REPORT_PY)))
        from wctgv_report import inputs, measures
        self.m = measures

        class Runs:  # what the measures ask of a study
            vary = ["cells"]
            runs = []

            def relevant(self, keys, solver):
                return list(keys)

            def solvers(self, runs=None):
                return inputs.Study.solvers(self, runs)

            def label(self, run, keys=None, solver=True, fallback=True):
                return ""

        self.study = Runs()

        def run(solver, cells, wall, u):
            return inputs.Run({"case": f"cells-{cells}", "solver": solver, "status": "ok",
                               "wall_s": wall, "params": {"cells": cells},
                               "latest": {"U_L2": u}}, 0, "summary.json")
        self.run = run

    def test_interpolates_each_solvers_curve_before_comparing(self):
        foam = [self.run("sonicLiquidFoam", 16, 0.6, 2.3e-3), self.run("sonicLiquidFoam", 32, 3.0, 5.7e-4),
                self.run("sonicLiquidFoam", 64, 16.75, 1.5e-4)]
        sph = [self.run("sph", 32, 2.0, 1.9e-3), self.run("sph", 64, 7.836, 4.67e-4)]
        text = self.m.work_precision_winner(self.study, foam + sph)
        # log t = log 3 + (log 16.75 - log 3) log(5.7e-4 / 4.67e-4) / log(5.7e-4 / 1.5e-4)
        f = math.log(5.7e-4 / 4.67e-4) / math.log(5.7e-4 / 1.5e-4)
        t = math.exp(math.log(3.0) + f * (math.log(16.75) - math.log(3.0)))
        self.assertAlmostEqual(t, 3.878, places=3)  # "about 4 s"
        self.assertAlmostEqual(self.m.time_to_reach(foam, 4.67e-4), t, places=12)
        self.assertTrue(text.startswith(
            f"sonicLiquidFoam is faster at U_L2 <= 0.000467 (sonicLiquidFoam {t:.4g} s, "
            "sph 7.836 s"), text)
        # Nothing to interpolate where the cheapest run is already below; never above the curve.
        self.assertEqual(self.m.time_to_reach(foam, 3e-3), 0.6)
        self.assertIsNone(self.m.time_to_reach(foam, 1e-4))

    def test_where_a_solver_stops_converging(self):
        curve = [self.run("sph", 16, 1.0, 1e-3), self.run("sph", 32, 4.0, 5e-4),
                 self.run("sph", 64, 16.0, 6e-4)]
        self.assertEqual(self.m.stops_converging(curve), 2)
        self.assertIsNone(self.m.stops_converging(curve[:2]))
        self.assertEqual(self.m.convergence_stops(self.study, curve),
                         ["sph stops converging past N = 32 (U_L2 0.0005 at N = 32, 0.0006 at "
                          "N = 64)"])


class SolutionTermsTest(unittest.TestCase):
    """scripts/solution-terms draws what `wctgv solution --terms` writes (needs WCTGV)."""

    def test_draws_both_figures(self):
        if not WCTGV:
            self.skipTest("no wctgv given (test_report.py REPORT_PY WCTGV)")
        tmp = tempfile.mkdtemp()
        try:
            terms = os.path.join(tmp, "terms")
            proc = subprocess.run([WCTGV, "solution", "--terms", terms, "--grid", "16",
                                   "--reynolds", "inf"], capture_output=True, text=True)
            self.assertEqual(proc.returncode, 0, proc.stderr)
            script = os.path.join(os.path.dirname(os.path.abspath(REPORT_PY)), "solution-terms")
            proc = subprocess.run([PYTHON, script, terms], capture_output=True, text=True)
            self.assertEqual(proc.returncode, 0, proc.stderr)
            for name in ("pressure-terms.png", "vorticity-terms.png"):
                with open(os.path.join(terms, name), "rb") as f:
                    self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            os.unlink(os.path.join(terms, "P4.csv"))
            proc = subprocess.run([PYTHON, script, terms], capture_output=True, text=True)
            self.assertEqual(proc.returncode, 3)
            self.assertEqual(proc.stderr, f"solution-terms: error: {terms}/P4.csv: not found "
                             "(write it with `wctgv solution --terms DIR`)\n")
        finally:
            shutil.rmtree(tmp)


class SolverStyleTest(unittest.TestCase):
    def setUp(self):
        sys.path.insert(0, os.path.dirname(os.path.abspath(REPORT_PY)))
        from wctgv_report import plotting
        self.plotting = plotting

    def test_known_solvers_keep_theirs_and_others_are_distinct_and_stable(self):
        names = ["pysph-wcsph", "sonicLiquidFoam", "pysph-edac-tvf", "sph", "spectral", "dualsph"]
        a = self.plotting.solver_styles(names)
        b = self.plotting.solver_styles(list(reversed(names)))
        self.assertEqual(set(a), set(names))
        for n in names:
            self.assertEqual(vars(a[n]), vars(b[n]), n)  # not the order of appearance
        self.assertEqual(a["sonicLiquidFoam"].colour, "tab:green")
        self.assertEqual(a["sph"].marker, "^")
        # The unknown names take the free styles in sorted order: none shares another's.
        for attr in ("colour", "marker"):
            values = [getattr(a[n], attr) for n in names]
            self.assertEqual(len(set(map(str, values))), len(names), attr)
        self.assertEqual(a["dualsph"].colour, self.plotting.OTHER_SOLVER_COLOURS[0])
        self.assertEqual(a["pysph-wcsph"].colour, self.plotting.OTHER_SOLVER_COLOURS[2])

    def test_the_sph_schemes_are_drawn_apart(self):
        names = ["sph (eulerian)", "sph (lagrangian)", "pysph-wcsph", "dualsph", "x", "y"]
        a = self.plotting.solver_styles(names)
        self.assertEqual(vars(a["sph (eulerian)"]), vars(self.plotting.solver_styles(["sph"])["sph"]))
        for attr in ("colour", "marker", "linestyle"):
            values = [str(getattr(a[n], attr)) for n in names]
            self.assertEqual(len(set(values)), len(names), attr)


# Two Mach numbers, both starts, both solvers: about 9 s of solver time on 2 cores. 24^2 because
# the particle solver steps at dt = dx / c0, N / 2 steps per acoustic period Ma / 2; Mach 0.05
# and 0.1 because to t = 0.2 Mach 0.2's ringing (f = 10) lies inside the spectrum's mean lobe
# (2 / T either side of 0), where no peak is taken.
HISTORY_SPEC = """name history;
scene   { reynolds inf; cells 24; endTime 0.2; writeInterval 0.05; }
vary    { mach (0.05 0.1); initialState (classic wc); }
solvers (openfoam sph);
figures (centrePressure centreSpectrum);
"""


class HistoryStudyTest(unittest.TestCase):
    """A real study's report from the centre pressure at every time step (centre.csv): the
    benchmark's figure as a curve, not the written times' zig-zag, the spectrum beside the
    predicted acoustic modes, the noise of the history beside the written times' (needs WCTGV)."""

    @classmethod
    def setUpClass(cls):
        if not WCTGV:
            raise unittest.SkipTest("no wctgv given (test_report.py REPORT_PY WCTGV)")
        cls.tmp = tempfile.mkdtemp()
        cls.dir = os.path.join(cls.tmp, "s")
        spec = os.path.join(cls.tmp, "history.spec")
        with open(spec, "w") as f:
            f.write(HISTORY_SPEC)
        env = dict(os.environ, WCTGV_SCRIPTS_DIR=os.path.dirname(os.path.abspath(REPORT_PY)))
        env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
        for args in (["study", spec, cls.dir], ["report", cls.dir]):
            proc = subprocess.run([WCTGV] + args, capture_output=True, text=True, env=env)
            if proc.returncode != 0:
                shutil.rmtree(cls.tmp)
                raise AssertionError(f"wctgv {args[0]}: exit {proc.returncode}: "
                                     f"{proc.stdout}{proc.stderr}")
        with open(os.path.join(cls.dir, "summary.json"), encoding="utf-8") as f:
            cls.study_summary = json.load(f)
        with open(os.path.join(cls.dir, "report", "summary.json"), encoding="utf-8") as f:
            cls.summary = json.load(f)
        with open(os.path.join(cls.dir, "report", "index.html"), encoding="utf-8") as f:
            cls.html = f.read()
        sys.path.insert(0, os.path.dirname(os.path.abspath(REPORT_PY)))
        from wctgv_report import inputs, measures
        from wctgv_report.figures import centre_pressure, centre_spectrum
        cls.m, cls.cp, cls.cs = measures, centre_pressure, centre_spectrum
        cls.study = inputs.Study(cls.dir, os.path.join(cls.tmp, "unused"))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def figure(self, name):
        return next(x for x in self.summary["figures"] if x["name"] == name)

    def test_every_run_has_a_history(self):
        runs = self.study_summary["runs"]
        self.assertEqual(len(runs), 8)
        for r in runs:
            self.assertEqual(r["status"], "ok", r)
            self.assertEqual(r["centreCsv"], os.path.join(os.path.dirname(r["errorsCsv"]),
                                                          "centre.csv"))

    def test_the_figure_draws_the_history_at_ten_points_a_period_or_more(self):
        drawn = self.cp.curves(self.study)
        self.assertEqual(len(drawn), 8)
        for r, t, e, source in drawn:
            self.assertEqual(source, "history", r.case)
            with open(os.path.join(self.dir, r.centre_csv), newline="") as f:
                rows = list(csv.DictReader(f))
            self.assertEqual(len(t), len(rows))
            self.assertEqual(float(rows[0]["time"]), 0.0)
            self.assertAlmostEqual(float(rows[-1]["time"]), 0.2, places=9)
            # The loudest mode's period is 1 / (2 c0) = Ma / 2: at least 10 steps in it, where
            # the written times (every 0.05) have 1 or 2.
            steps = [float(b["time"]) - float(a["time"]) for a, b in zip(rows, rows[1:])]
            self.assertGreaterEqual(r.p("mach") / 2 / max(steps), 10, r.case)
            self.assertAlmostEqual(self.m.points_per_period(r, t), r.p("mach") / 2 / max(steps))
            p, exact = float(rows[3]["pCentre"]), float(rows[3]["pCentreExact"])
            self.assertAlmostEqual(e[3], (p - exact) / exact, places=12)
        self.assertRegex(self.figure("centrePressure")["note"],
                         r"^Curves from each run's centre pressure at every time step "
                         r"\(centre.csv\): at least [0-9]+ points per acoustic period Ma/2")
        self.assertRegex(self.html, '<img alt="centrePressure" src="data:image/png;base64,')

    def test_the_noise_table_has_the_history_beside_the_written_times(self):
        fig = self.figure("centrePressure")
        col = {c: i for i, c in enumerate(fig["columns"])}
        self.assertEqual(len(fig["rows"]), 4)  # 2 solvers x 2 Mach numbers
        by_case = {(r["case"], r["solver"]): r for r in self.study_summary["runs"]}
        for row in fig["rows"]:
            self.assertEqual(row[col["noise from"]], "history")
            solver, ma = row[col["solver"]], row[col["Ma"]]
            errors = {}
            for init in ("classic", "wc"):
                run = by_case[(f"mach-{ma:g}_initialState-{init}", solver)]
                with open(os.path.join(self.dir, os.path.dirname(run["errorsCsv"]),
                                       "summary.json"), encoding="utf-8") as f:
                    errors[init] = json.load(f)
                self.assertEqual(errors[init]["acousticNoiseFrom"], "history")
                self.assertEqual(row[col[f"noise {init}"]], errors[init]["acousticNoise"])
                self.assertEqual(row[col[f"written-times noise {init}"]],
                                 errors[init]["acousticNoiseSampled"])
            self.assertAlmostEqual(row[col["ratio wc/classic"]], errors["wc"]["acousticNoise"] /
                                   errors["classic"]["acousticNoise"], places=12)
            self.assertAlmostEqual(row[col["written-times ratio"]],
                                   errors["wc"]["acousticNoiseSampled"] /
                                   errors["classic"]["acousticNoiseSampled"], places=12)
            self.assertGreaterEqual(row[col["points per period"]], 10)

    def test_the_finding_states_the_ratio_from_the_histories(self):
        for f in self.summary["keyFindings"]:
            if f["measure"] != "noise ratio":
                continue
            self.assertIn("from the centre pressure at every time step (the written times "
                          "alone give ", f["sentence"])
        fig = self.figure("centrePressure")
        col = {c: i for i, c in enumerate(fig["columns"])}
        ratios = {(r[col["solver"]], r[col["Ma"]]): r[col["ratio wc/classic"]] for r in fig["rows"]}
        found = {f["where"]: f["value"] for f in self.summary["keyFindings"]
                 if f["measure"] == "noise ratio"}
        self.assertEqual(found, {f"{s}, Ma={ma:g}, Re=inf": v for (s, ma), v in ratios.items()})

    def test_the_loudest_mode_finding(self):
        found = {f["where"]: f for f in self.summary["keyFindings"]
                 if f["measure"] == "loudest mode"}
        self.assertEqual(sorted(found), ["sonicLiquidFoam, classic", "sph (eulerian), classic"])
        for f in found.values():
            solver = f["where"].split(",")[0]
            runs = sorted((r for r in self.study.runs if r.solver == solver and
                           r.p("initialState") == "classic"), key=lambda r: r.p("mach"))
            tops = [max(r.spectrum["peaks"], key=lambda p: p["amplitude"]) for r in runs]
            self.assertEqual(f["value"], [t["frequency"] for t in tops])
            for t, m, r in zip(tops, f["expected"], runs):
                self.assertIn(m, [x["frequency"] for x in r.spectrum["acousticModes"]])
                self.assertLessEqual(abs(t["frequency"] - m), 2 / 0.2)
            self.assertIn(f"at Mach 0.05 f = {tops[0]['frequency']:.4g} against |k|/2π = ",
                          f["sentence"])

    def test_the_spectrum_is_drawn_with_the_predicted_modes(self):
        fig = self.figure("centreSpectrum")
        self.assertEqual(fig["file"], "figures/centreSpectrum.png")
        self.assertRegex(self.html, '<img alt="centreSpectrum" src="data:image/png;base64,')
        panels = self.cs.panels(self.study)
        self.assertEqual(len(panels), 4)
        for solver, re, ma, runs, modes in panels:
            self.assertEqual(len(runs), 2)
            # f = c0 |k| / 2 pi, c0 = 1 / Ma, for 2 pi (2,0), (2,2), (1,3), (4,0), (2,4)
            self.assertEqual([self.m.mode_label(m["k"]) for m in modes],
                             ["2", "√8", "√10", "4", "√20"])
            for m in modes:
                self.assertAlmostEqual(m["frequency"], m["k"] / (2 * math.pi) / ma, places=9)
            for r in runs:
                self.assertTrue(r.spectrum["peaks"])
        col = {c: i for i, c in enumerate(fig["columns"])}
        self.assertEqual(len(fig["rows"]), 8)
        for row in fig["rows"]:
            # Each run's centre rings at an acoustic mode, to the spectrum's resolution (the
            # Hann window's main lobe, 2 / T either side: 10 here).
            self.assertLessEqual(abs(row[col["strongest frequency"]] - row[col["mode frequency"]]),
                                 2 / 0.2, row)


# The synthetic study's expectations: a tight bound that fails, a loose one that passes, one that
# matches no run, the stability count (SPH: 2 of 4 accurate) and an energy change that holds.
EXPECT = """expect
{
    tight   { measure noiseRatio; solver openfoam; cells 24; max 0.05; }
    loose   { measure noiseRatio; solver sonicLiquidFoam; cells 24; max 0.2; }
    nothing { measure error; norm U_L2; solver sph; mach 0.2; max 1; }
    stable  { measure accurateRuns; solver sph; min 1; }
    energy  { measure keChange; solver sonicLiquidFoam; maxAbs 0.01; }
}
"""


# Appended to a copy of index.html: on load, what a reader's browser shows, as JSON in the DOM
# that --dump-dom prints: whether each image decoded, whether each internal link has its target,
# and where the "At a glance" heading and its table lie in the window.
BROWSER_PROBE = """<script>
window.addEventListener("load", function () {
  var out = {images: [], links: [], glance: null, height: window.innerHeight};
  document.querySelectorAll("img").forEach(function (i) {
    out.images.push({alt: i.alt, ok: i.complete && i.naturalWidth > 0});
  });
  document.querySelectorAll("a[href]").forEach(function (a) {
    var h = a.getAttribute("href");
    if (h.charAt(0) === "#")
      out.links.push({href: h, ok: !!document.getElementById(decodeURIComponent(h.slice(1)))});
  });
  var g = document.getElementById("at-a-glance"), t = g && g.nextElementSibling;
  while (t && t.tagName !== "TABLE") t = t.nextElementSibling;
  if (g && t) out.glance = {top: g.getBoundingClientRect().top,
                            bottom: t.getBoundingClientRect().bottom};
  var p = document.createElement("pre");
  p.id = "wctgv-browser-probe";
  p.textContent = JSON.stringify(out);
  document.body.appendChild(p);
});
</script>
"""
CHROMIUM = next((p for p in ("/usr/bin/chromium", "/usr/bin/chromium-browser")
                 if os.path.exists(p)), None)


def in_chromium(index_html, width=1400, height=900):
    """What headless Chromium (Debian's chromium) makes of a report page in a window of
    width x height: BROWSER_PROBE's JSON."""
    import html as htmllib
    import re
    tmp = tempfile.mkdtemp()
    try:
        page = os.path.join(tmp, "index.html")
        with open(index_html, encoding="utf-8") as f:
            text = f.read()
        with open(page, "w", encoding="utf-8") as f:
            f.write(text.replace("</body>", BROWSER_PROBE + "</body>"))
        proc = subprocess.run(
            [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
             f"--user-data-dir={tmp}/profile", f"--window-size={width},{height}",
             "--dump-dom", "file://" + page],
            capture_output=True, text=True, timeout=120)
        got = re.search(r'<pre id="wctgv-browser-probe">(.*?)</pre>', proc.stdout, re.S)
        if not got:
            raise AssertionError(f"chromium: exit {proc.returncode}, no probe: {proc.stderr[-2000:]}")
        return json.loads(htmllib.unescape(got.group(1)))
    finally:
        shutil.rmtree(tmp)


class ChecksTest(unittest.TestCase):
    """`wctgv report` on the synthetic study with an expect block: exit 7, junit.xml, the
    "Checks" section and "At a glance" first, the checks' numbers those of the findings (needs
    WCTGV)."""

    @classmethod
    def setUpClass(cls):
        if not WCTGV:
            raise unittest.SkipTest("no wctgv given (test_report.py REPORT_PY WCTGV)")
        cls.tmp = tempfile.mkdtemp()
        cls.study = Synthetic(cls.tmp)
        with open(os.path.join(FIXTURE, "study.spec"), encoding="utf-8") as f:
            cls.spec = f.read() + EXPECT
        with open(os.path.join(cls.study.dir, "study.dict"), "w") as f:
            f.write(cls.spec)
        cls.env = dict(os.environ, WCTGV_SCRIPTS_DIR=os.path.dirname(os.path.abspath(REPORT_PY)))
        cls.proc = subprocess.run([WCTGV, "report", cls.study.dir], capture_output=True,
                                  text=True, env=cls.env)
        out = os.path.join(cls.study.dir, "report")
        with open(os.path.join(out, "report.md"), encoding="utf-8") as f:
            cls.md = f.read()
        with open(os.path.join(out, "index.html"), encoding="utf-8") as f:
            cls.html = f.read()
        with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
            cls.summary = json.load(f)
        import xml.etree.ElementTree as ET
        cls.junit = ET.parse(os.path.join(out, "junit.xml")).getroot()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def test_a_failed_check_exits_7_with_a_line_each(self):
        self.assertEqual(self.proc.returncode, 7, self.proc.stdout + self.proc.stderr)
        failed = [l for l in self.proc.stdout.splitlines() if l.startswith("check failed: ")]
        self.assertEqual([l.split()[2] for l in failed], ["tight", "nothing", "stable"])
        self.assertIn("wctgv: error: 3 of 5 expectations not met", self.proc.stderr)

    def test_junit_has_a_testcase_per_expectation(self):
        suites = self.junit.findall("testsuite")
        self.assertEqual(len(suites), 1)
        self.assertEqual(suites[0].get("name"), "default")
        self.assertEqual((suites[0].get("tests"), suites[0].get("failures")), ("5", "3"))
        cases = {c.get("name"): c for c in suites[0].findall("testcase")}
        self.assertEqual(list(cases), ["tight", "loose", "nothing", "stable", "energy"])
        self.assertIsNone(cases["loose"].find("failure"))
        msg = cases["tight"].find("failure").get("message")
        self.assertEqual(msg, "noiseRatio = 0.1 [sonicLiquidFoam cells-24_initialState-wc, "
                              "sonicLiquidFoam cells-24_initialState-classic]; expected max 0.05 "
                              "(1 of 1 outside)")
        self.assertIn("matched no run (solver sph, mach 0.2)",
                      cases["nothing"].find("failure").get("message"))
        self.assertIn("accurateRuns = 0.5 [sph cells-16_initialState-classic",
                      cases["stable"].find("failure").get("message"))

    def test_the_checks_measure_what_the_findings_say(self):
        checks = {c["name"]: c for c in self.summary["checks"]}
        finding = next(f for f in self.summary["keyFindings"] if f["measure"] == "noise ratio"
                       and f["where"] == "sonicLiquidFoam, Ma=0.1, Re=100")  # 24², the finest
        self.assertAlmostEqual(checks["loose"]["groups"][0]["value"], finding["value"], places=12)
        ke = next(f for f in self.summary["keyFindings"] if f["measure"] == "ke change"
                  and f["where"].startswith("sonicLiquidFoam"))
        self.assertAlmostEqual(max((g["value"] for g in checks["energy"]["groups"]), key=abs),
                               ke["value"], places=12)
        stab = next(f for f in self.summary["keyFindings"] if f["measure"] == "stability"
                    and f["where"].startswith("sph"))
        self.assertEqual(checks["stable"]["groups"][0]["value"], stab["value"] / 4)

    def test_at_a_glance_is_the_first_table_and_names_the_scheme(self):
        first_table = self.md.index("\n| ")
        self.assertLess(self.md.index("## At a glance"), first_table)
        self.assertLess(first_table, self.md.index("## Key findings"))
        self.assertLess(self.md.index("## At a glance"), self.md.index("![centrePressure]"))
        self.assertLess(self.md.index("![centrePressure]"), self.md.index("## Key findings"))
        glance = self.summary["atAGlance"]
        rows = {r[0]: r for r in glance["rows"]}
        self.assertEqual(list(rows), ["sonicLiquidFoam", "sph (lagrangian)"])
        self.assertEqual(rows["sonicLiquidFoam"][1:3], ["0.1 on 24²", "≤ 0.05: FAIL; ≤ 0.2: pass"])
        self.assertEqual(rows["sph (lagrangian)"][7:9], ["2 of 4 accurate", "≥ 100%: FAIL"])
        self.assertEqual(rows["sph (lagrangian)"][3], "1.5")  # the wc start's order of U_L2
        self.assertEqual(rows["sonicLiquidFoam"][5:7], ["-0.1%", "|·| ≤ 1%: pass"])
        self.assertIn("| sph (lagrangian) |", self.md)

    def test_checks_section(self):
        self.assertIn('<h2 id="checks">Checks</h2>', self.html)
        self.assertIn('<a href="#checks">Checks</a>', self.html)
        self.assertIn("## Checks", self.md)
        self.assertIn("2 of 5 checks pass; failed: tight, nothing, stable.", self.md)

    def test_in_headless_chromium(self):
        if not CHROMIUM:
            self.skipTest("Debian's chromium is not installed (apt-get install chromium): the "
                          "report is not opened in a browser")
        got = in_chromium(os.path.join(self.study.dir, "report", "index.html"))
        self.assertEqual(len(got["images"]), len(FIGURES))
        self.assertEqual([i["alt"] for i in got["images"] if not i["ok"]], [])
        self.assertIn({"href": "#checks", "ok": True}, got["links"])
        self.assertEqual([a["href"] for a in got["links"] if not a["ok"]], [])
        # "At a glance" and its table whole on the first screen of a 1400 x 900 window.
        self.assertLessEqual(got["height"], 900)  # the viewport: the window less its frame
        self.assertIsNotNone(got["glance"])
        self.assertLessEqual(got["glance"]["bottom"], got["height"], got["glance"])

    def test_an_expect_file_checks_without_the_spec(self):
        path = os.path.join(self.tmp, "loose.expect")
        with open(path, "w") as f:
            f.write("expect { loose { measure noiseRatio; solver sonicLiquidFoam; cells 24; "
                    "max 0.2; } }\n")
        out = os.path.join(self.tmp, "r2")
        proc = subprocess.run([WCTGV, "report", self.study.dir, "--out", out, "--expect", path],
                              capture_output=True, text=True, env=self.env)
        self.assertEqual(proc.returncode, 0, proc.stdout + proc.stderr)
        self.assertIn("checks: 1 of 1 passed", proc.stdout)
        with open(os.path.join(out, "junit.xml"), encoding="utf-8") as f:
            self.assertIn('<testcase name="loose"', f.read())
        with open(os.path.join(self.study.dir, "study.dict"), encoding="utf-8") as f:
            self.assertEqual(f.read(), self.spec)
        with open(path, "w") as f:
            f.write("expect { x { measure noise; max 1; } }\n")
        proc = subprocess.run([WCTGV, "report", self.study.dir, "--out", out, "--expect", path],
                              capture_output=True, text=True, env=self.env)
        self.assertEqual(proc.returncode, 3)
        self.assertEqual(proc.stderr, f"wctgv: error: {path}:1: entry 'measure': unknown measure "
                                      "'noise'; expected one of: noiseRatio, order, keChange, "
                                      "error, accurateRuns\n")


class FixtureShapeTest(unittest.TestCase):
    """The fixture has the shape of what `wctgv study` writes today (needs WCTGV)."""

    def test_a_real_study_writes_the_fixture_shape(self):
        if not WCTGV:
            self.skipTest("no wctgv given (test_report.py REPORT_PY WCTGV)")
        tmp = tempfile.mkdtemp()
        try:
            spec = os.path.join(tmp, "tiny.spec")
            with open(spec, "w") as f:
                f.write("name tiny;\nscene { mach 0.1; reynolds 100; endTime 0.02; "
                        "writeInterval 0.01; }\nvary { cells (8 12); }\nsolvers (sph);\n"
                        "figures (ke convergence);\n")
            proc = subprocess.run([WCTGV, "study", spec, os.path.join(tmp, "s")],
                                  capture_output=True, text=True)
            self.assertEqual(proc.returncode, 0, proc.stdout + proc.stderr)
            with open(os.path.join(tmp, "s", "summary.json"), encoding="utf-8") as f:
                got = json.load(f)
            with open(os.path.join(tmp, "s", "results.csv"), newline="", encoding="utf-8") as f:
                header = next(csv.reader(f))
        finally:
            shutil.rmtree(tmp)
        want, want_header, _, _ = read_fixture()
        redo = " (the study's output changed: make the fixture again, see this file's docstring)"
        self.assertEqual(list(got), list(want), "summary.json's keys" + redo)
        run, fixture_run = got["runs"][0], want["runs"][0]
        self.assertEqual(list(run), list(fixture_run), "a run's keys" + redo)
        self.assertEqual(list(run["latest"]), list(fixture_run["latest"]),
                         "a run's latest values" + redo)
        self.assertLessEqual(set(fixture_run["params"]), set(run["params"]), "params" + redo)
        self.assertTrue(got["orders"])
        self.assertEqual(list(got["orders"][0]), list(want["orders"][0]), "an order's keys" + redo)
        params = set(run["params"])
        self.assertEqual([c for c in header if c not in params],
                         [c for c in want_header if c not in set(fixture_run["params"])],
                         "results.csv's columns" + redo)


if __name__ == "__main__":
    REPORT_PY = sys.argv.pop(1)
    FIGURES = report_figures()
    if len(sys.argv) > 1 and not sys.argv[1].startswith("-"):
        WCTGV = sys.argv.pop(1)
    unittest.main()
