#!/usr/bin/env python3
"""scripts/report.py on a small synthetic study output (no solver runs): the html embeds every
figure and the findings, the findings' sentences carry the numbers they were made from with
their caveats and expected values, and the stability classes tell blown-up, degraded and
accurate runs apart.

    test_report.py REPORT_PY        (CTest: study.report)
"""
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

REPORT_PY = None
PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
NORMS = [{"name": "U_L2", "field": "U", "kind": "L2", "meaning": "L2 velocity error"},
         {"name": "p_L2", "field": "p", "kind": "L2", "meaning": "L2 pressure error"}]
COLUMNS = ["time", "U_L2", "U_L2rel", "p_L2", "ke", "ke_exact", "ke_relerr", "pCentre",
           "pCentre_exact", "pCentre_relerr"]
FIGURES = ["centrePressure", "ke", "convergence", "workPrecision", "stability", "contours"]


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


class Synthetic:
    """A study with two solvers at 32^2 and 64^2, classic and wc, Mach 0.1, Re 100."""

    def __init__(self, root):
        self.dir = os.path.join(root, "s")
        os.makedirs(self.dir)
        runs, results = [], []
        # (solver, cells, init) -> (noise, ke change, U_L2rel, status)
        plan = {("sonicLiquidFoam", 32, "classic"): (0.0143, -0.001, 0.002, "ok"),
                ("sonicLiquidFoam", 32, "wc"): (0.0111, -0.001, 0.001, "ok"),
                ("sonicLiquidFoam", 64, "classic"): (0.0110, -0.001, 0.004, "ok"),
                ("sonicLiquidFoam", 64, "wc"): (0.0011, -0.001, 0.0003, "ok"),
                ("sph", 32, "classic"): (0.02, -0.97, 0.5, "ok"),       # lost 97%: degraded
                ("sph", 32, "wc"): (0.02, -0.01, 0.02, "failed"),       # blew up
                ("sph", 64, "classic"): (0.008, -0.002, 0.01, "ok"),
                ("sph", 64, "wc"): (0.002, -0.002, 0.005, "ok")}
        for (solver, cells, init), (noise, ke_end, u_rel, status) in plan.items():
            case = f"cells-{cells}_initialState-{init}"
            rows = series(noise, ke_end, u_rel, n=6 if status == "failed" else 11)
            for r in rows:
                results.append({"case": case, "solver": solver, "status": status, **r})
            runs.append({"case": case, "solver": solver, "status": status,
                         "message": "NaN in rho" if status == "failed" else "",
                         "failedAt": 0.5 if status == "failed" else None,
                         "reachedTime": rows[-1]["time"], "wall_s": cells / 8.0,
                         "cpu_s": cells / 8.0, "acousticNoise": noise,
                         "acousticNoiseMeanFree": noise,
                         "params": {"mach": 0.1, "reynolds": 100, "cells": cells,
                                    "initialState": init},
                         "latest": rows[-1]})
        orders = [
            {"solver": "sonicLiquidFoam", "fixed": {"initialState": "classic"}, "norm": "U_L2",
             "order": -0.97, "cells": [32, 64], "errors": [5.18e-4, 1.014e-3]},
            {"solver": "sonicLiquidFoam", "fixed": {"initialState": "wc"}, "norm": "U_L2",
             "order": 0.55, "cells": [32, 64], "errors": [4.97e-4, 2.83e-4]},
            {"solver": "sph", "fixed": {"initialState": "wc"}, "norm": "U_L2",
             "order": 1.5, "cells": [32, 64], "errors": [1e-2, 3.5e-3]}]
        summary = {"study": "synthetic", "title": "Synthetic study", "command": "wctgv study x",
                   "figures": FIGURES, "vary": ["cells", "initialState"],
                   "orderNorms": NORMS, "runs": runs, "orders": orders}
        with open(os.path.join(self.dir, "summary.json"), "w") as f:
            json.dump(summary, f)
        with open(os.path.join(self.dir, "results.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, ["case", "solver", "status"] + COLUMNS)
            w.writeheader()
            w.writerows(results)
        data = os.path.join(self.dir, "report", "data")
        os.makedirs(data)
        n = 8
        with open(os.path.join(data, "contours.json"), "w") as f:
            json.dump({"case": "cells-64_initialState-wc", "time": 1, "cells": n,
                       "file": "contours.csv", "solvers": ["sonicLiquidFoam", "sph"]}, f)
        with open(os.path.join(data, "contours.csv"), "w") as f:
            f.write("x,y,p_exact,omega_exact,p_sonicLiquidFoam,omega_sonicLiquidFoam,"
                    "p_sph,omega_sph\n")
            for j in range(n):
                for i in range(n):
                    x, y = (i + 0.5) / n, (j + 0.5) / n
                    p = (math.cos(4 * math.pi * x) + math.cos(4 * math.pi * y)) / 4
                    w = 4 * math.pi * math.sin(2 * math.pi * x) * math.sin(2 * math.pi * y)
                    # SPH's pressure carries a mean offset of 0.3: the map must not show it.
                    f.write(f"{x},{y},{p},{w},{p * 1.001},{w * 0.999},{p + 0.3},{w * 0.98}\n")


class ReportTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        cls.study = Synthetic(cls.tmp)
        out = os.path.join(cls.study.dir, "report")
        cls.proc = subprocess.run([PYTHON, REPORT_PY, cls.study.dir, out],
                                  capture_output=True, text=True)
        with open(os.path.join(out, "index.html"), encoding="utf-8") as f:
            cls.html = f.read()
        with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
            cls.summary = json.load(f)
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
        f = self.finding("noise ratio", "sonicLiquidFoam, Ma=0.1, Re=100, N=64")
        self.assertAlmostEqual(f["value"], 0.0011 / 0.0110, places=12)
        self.assertEqual(f["expected"], 0.1)  # the benchmark: about Ma
        self.assertIn("cuts sonicLiquidFoam's centre-pressure noise 10x (0.011 to 0.0011)",
                      f["sentence"])
        self.assertIn("predicts about Ma = 0.1", f["sentence"])
        self.assertIsNone(f["caveat"])  # ratio at Ma: nothing to excuse

    def test_coarse_resolution_has_its_caveat(self):
        f = self.finding("noise ratio", "sonicLiquidFoam, Ma=0.1, Re=100, N=32")
        self.assertAlmostEqual(f["value"], 0.0111 / 0.0143, places=12)
        self.assertIn("0.7762", f["sentence"])  # 4 significant digits
        self.assertIn("32² is too coarse to show the headline", f["caveat"])
        self.assertIn("on 64² it is 0.1", f["caveat"])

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
        self.assertEqual(cls[("cells-32_initialState-classic", "sph")], "degraded")
        self.assertEqual(cls[("cells-32_initialState-wc", "sph")], "blown up")
        self.assertEqual(cls[("cells-64_initialState-wc", "sph")], "accurate")

    def test_ke_relative_to_t0(self):
        f = self.finding("ke change", "sonicLiquidFoam")
        self.assertAlmostEqual(f["value"], -0.001, places=9)
        self.assertEqual(f["expected"], 0.0)  # ke_exact constant in the synthetic series

    def test_definitions_of_every_measure_shown(self):
        terms = {d["term"] for d in self.summary["definitions"]}
        for t in ("noise", "mean-free noise", "noise ratio", "observed order", "ke change",
                  "stability", "viscous floor", "U_L2", "p_L2"):
            self.assertIn(t, terms)

    def test_contours_mean_free_pressure(self):
        table = next(x for x in self.summary["figures"] if x["name"] == "contours")
        rows = {(r[0], r[1]): r for r in table["rows"]}
        # SPH's 0.3 offset is removed: its mean-free error is zero to round-off.
        self.assertLess(rows[("sph", "p - mean(p)")][2], 1e-12)
        self.assertGreater(rows[("sonicLiquidFoam", "p - mean(p)")][2], 1e-5)


if __name__ == "__main__":
    REPORT_PY = sys.argv.pop(1)
    unittest.main()
