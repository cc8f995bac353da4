#!/usr/bin/python3
"""Recompute wctgv's particle measures of another code's output without wctgv's code.

    independent_check.py PARTICLES --mach 0.1 --reynolds inf --start wc --cells 32 [--case CASE]

PARTICLES is PySPH's output directory (its *.hdf5 files; array "fluid"), or, with --builtin-sph,
wctgv's own CASE/sph (the built-in SPH's <time>/particles: used once to show that this script
reproduces wctgv's numbers on a run wctgv measured itself).

For each file: the time (PySPH's solver_data attribute t; the header's for --builtin-sph), then,
with V = m/rho the particle volume and the exact solution of docs/solution.md at the particle
positions (the classic vortex for a classic start, the weakly-compressible one for wc: wctgv
measures against the state the case was started from),
  U_L2       sqrt(sum V |u - u_exact|^2 / sum V)
  ke_relerr  (sum m |u|^2/2 / sum m) / ke_exact - 1, ke_exact = F^2/4 (wctgv's closed form;
             --ke-exact quadrature takes sum(rho |u|^2/2)/sum(rho) of the exact field on a
             fine lattice instead: they differ by O(Ma^4) for the wc solution)
  pCentre    p_exact(0.5, 0.5) + the Shepard interpolation at (0.5, 0.5) of the particles' p
             errors, weights W(r, h) V with Wendland's C2 kernel, h = hOverDx/N
and over the files the acoustic noise sqrt(mean((pCentre - pCentre_exact)^2 / (F^2/2)^2)),
F = exp(-8 pi^2 t/Re), and the same with each file's volume-weighted mean of p and of p_exact
removed from pCentre and pCentre_exact (acousticNoiseMeanFree).

With --case it compares against CASE/postProcessing/<--measures>/errors.csv and summary.json
(written by `wctgv errors CASE --particles ...`, or `wctgv sph` for --measures wctgv-sph) and
exits 1 if either noise or any time's U_L2 differs by more than 1% relative, or ke_relerr by more than
1% of its value or 1e-6 absolute, whichever is larger; both numbers are printed. Exit 2: bad
arguments or files. Needs numpy and h5py (PySPH files) only.
"""

import argparse
import csv
import glob
import json
import math
import os
import sys

import numpy as np

PI = math.pi
K = 2.0 * PI
REL_TOL = 0.01
KE_ABS_TOL = 1e-6
# U_L2 of an exact start is zero (to rounding) at t = 0: a relative test alone cannot pass there.
U_ABS_TOL = 1e-12
TIME_TOL = 1e-9


def fail(message):
    print("independent_check: " + message, file=sys.stderr)
    sys.exit(2)


class Exact:
    """docs/solution.md, to first order in eps = Ma^2, viscous forms D, N, K."""

    def __init__(self, mach, reynolds, start, form):
        self.eps = mach * mach
        self.nu = 0.0 if math.isinf(reynolds) else 1.0 / reynolds
        self.classic = start == "classic"
        self.form = form

    def decay(self, t):
        return math.exp(-8.0 * PI * PI * self.nu * t)

    def fields(self, x, y, t):
        F = self.decay(t)
        X, Y = K * np.asarray(x, float), K * np.asarray(y, float)
        sX, cX, sY, cY = np.sin(X), np.cos(X), np.sin(Y), np.cos(Y)
        c2X, c2Y = np.cos(2 * X), np.cos(2 * Y)
        u = F * sX * cY
        v = -F * cX * sY
        p = F * F * (c2X + c2Y) / 4.0
        if not self.classic:
            s2X, s2Y = np.sin(2 * X), np.sin(2 * Y)
            s3X, c3X, s3Y, c3Y = np.sin(3 * X), np.cos(3 * X), np.sin(3 * Y), np.cos(3 * Y)
            c4X, c4Y = np.cos(4 * X), np.cos(4 * Y)
            nu, eps = self.nu, self.eps
            u3 = (97 * sX * c3Y - 221 * s3X * cY + 63 * s3X * c3Y) / 3040.0
            v3 = (221 * cX * s3Y - 97 * c3X * sY - 63 * c3X * s3Y) / 3040.0
            u = u + eps * (F ** 2 * nu * K / 2 * s2X + F ** 3 * u3)
            v = v + eps * (F ** 2 * nu * K / 2 * s2Y + F ** 3 * v3)
            p2 = 4 * PI * PI * nu * nu / 3 * (c2X + c2Y) if self.form == "N" else 0.0
            cv = {"D": PI / 10, "N": -PI / 15, "K": PI / 5}[self.form]
            p3 = nu * cv * (c3X * cY - cX * c3Y)
            p4 = (31.0 / 6080 * (c2X + c2Y - c4X - c4Y) + 159.0 / 1520 * c2X * c2Y
                  - 1.0 / 190 * (c2X * c4Y + c4X * c2Y))
            p = p + eps * (F ** 2 * p2 + F ** 3 * p3 + F ** 4 * p4)
        return u, v, p, 1.0 + self.eps * p

    def ke_closed(self, t):
        return self.decay(t) ** 2 / 4.0

    def ke_quadrature(self, t, n=256):
        # The midpoint rule on the torus is exact for trigonometric polynomials of degree < n.
        c = (np.arange(n) + 0.5) / n
        x, y = np.meshgrid(c, c)
        u, v, _, rho = self.fields(x, y, t)
        return float(np.sum(rho * (u * u + v * v) / 2) / np.sum(rho))


def wendland_c2(r, h):
    q = r / h
    return np.where(q < 2.0, (1 - q / 2) ** 4 * (2 * q + 1), 0.0)  # normalisation cancels


def measure(exact, t, x, y, u, v, p, rho, m, h):
    ue, ve, pe, _ = exact.fields(x, y, t)
    V = m / rho
    u_l2 = math.sqrt(np.sum(V * ((u - ue) ** 2 + (v - ve) ** 2)) / np.sum(V))
    ke = np.sum(m * (u * u + v * v) / 2) / np.sum(m)
    dx = (x - 0.5 + 0.5) % 1.0 - 0.5  # nearest image on the unit torus
    dy = (y - 0.5 + 0.5) % 1.0 - 0.5
    w = wendland_c2(np.hypot(dx, dy), h) * V
    if not np.sum(w) > 0:
        fail("no particle within 2h of the centre at t = %g" % t)
    pc_exact = float(exact.fields(np.array([0.5]), np.array([0.5]), t)[2][0])
    pc = pc_exact + np.sum(w * (p - pe)) / np.sum(w)
    return {"time": t, "U_L2": u_l2, "ke": ke, "pCentre": pc, "pCentre_exact": pc_exact,
            "pMean": np.sum(V * p) / np.sum(V), "pMean_exact": np.sum(V * pe) / np.sum(V)}


def read_pysph(directory):
    import h5py
    files = glob.glob(os.path.join(directory, "*.hdf5"))
    if not files:
        fail("%s: no PySPH .hdf5 files" % directory)
    out = []
    for path in files:
        with h5py.File(path, "r") as f:
            try:
                t = float(f["solver_data"].attrs["t"])
                a = f["particles/fluid/arrays"]
                cols = {k: np.asarray(a[k], float) for k in ("x", "y", "u", "v", "p", "rho", "m")}
            except KeyError as e:
                fail("%s: missing %s (expected solver_data.t and particles/fluid/arrays/"
                     "{x,y,u,v,p,rho,m})" % (path, e))
        out.append((t, path, cols))
    return sorted(out, key=lambda r: r[0])


def read_builtin(directory):
    """wctgv sph's CASE/sph/<time>/particles: one header line ("wctgv-sph 1 particles N time T
    fields x y u v p rho mass float64 LSB"), then each field's N float64 in turn. Its
    particles.vtp beside it has no mass, which V = m/rho needs. For the one-off validation."""
    out = []
    for d in os.listdir(directory):
        path = os.path.join(directory, d, "particles")
        if not os.path.isfile(path):
            continue
        blob = open(path, "rb").read()
        end = blob.index(b"\n")
        words = blob[:end].decode().split()
        n, t = int(words[words.index("particles") + 1]), float(words[words.index("time") + 1])
        names = words[words.index("fields") + 1:words.index("float64")]
        data = np.frombuffer(blob[end + 1:], "<f8").reshape(len(names), n)
        c = dict(zip(names, data))
        c["m"] = c.pop("mass")
        out.append((t, path, c))
    if not out:
        fail("%s: no <time>/particles" % directory)
    return sorted(out, key=lambda r: r[0])


def within(ours, theirs, rel, floor):
    return abs(ours - theirs) <= max(rel * abs(theirs), floor)


def relative(ours, theirs):
    return "  (rel. diff %.1e)" % (abs(ours - theirs) / abs(theirs)) if theirs else ""


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("particles", help="PySPH's output directory (or CASE/sph with --builtin-sph)")
    ap.add_argument("--mach", type=float, required=True)
    ap.add_argument("--reynolds", default="inf", help="a number or inf (default inf)")
    ap.add_argument("--start", choices=("wc", "classic"), required=True)
    ap.add_argument("--cells", type=int, required=True, help="N of the N x N lattice")
    ap.add_argument("--viscous-form", choices=("D", "N", "K"), default="D")
    ap.add_argument("--h-over-dx", type=float, default=2.5)
    ap.add_argument("--ke-exact", choices=("closed", "quadrature"), default="closed")
    ap.add_argument("--builtin-sph", action="store_true",
                    help="PARTICLES is wctgv's CASE/sph (built-in SPH) instead of PySPH's")
    ap.add_argument("--case", help="compare with this case's errors.csv and summary.json")
    ap.add_argument("--measures", default="wctgv-particles",
                    help="folder of CASE/postProcessing to compare with (default "
                         "wctgv-particles; wctgv-sph for the built-in SPH)")
    a = ap.parse_args()
    reynolds = math.inf if a.reynolds.lower() == "inf" else float(a.reynolds)
    exact = Exact(a.mach, reynolds, a.start, a.viscous_form)
    h = a.h_over_dx / a.cells

    series = read_builtin(a.particles) if a.builtin_sph else read_pysph(a.particles)
    rows = []
    for t, path, c in series:
        n = c["x"].size
        if n != a.cells * a.cells:
            fail("%s: %d particles, expected %d" % (path, n, a.cells * a.cells))
        if not all(np.all(np.isfinite(c[k])) for k in c):
            fail("%s: NaN or Inf" % path)
        r = measure(exact, t, c["x"], c["y"], c["u"], c["v"], c["p"], c["rho"], c["m"], h)
        ke_ex = exact.ke_closed(t) if a.ke_exact == "closed" else exact.ke_quadrature(t)
        r["ke_relerr"] = r["ke"] / ke_ex - 1.0
        rows.append(r)
    def rms(error):
        return math.sqrt(sum((error(r) / (0.5 * exact.decay(r["time"]) ** 2)) ** 2
                             for r in rows) / len(rows))
    noise = rms(lambda r: r["pCentre"] - r["pCentre_exact"])
    # The domain means removed: a drifting mean pressure is a volume error, not sound.
    noise_free = rms(lambda r: r["pCentre"] - r["pMean"] - (r["pCentre_exact"] - r["pMean_exact"]))

    print("%-12s %-12s %-12s %-12s" % ("time", "U_L2", "ke_relerr", "pCentre_relerr"))
    for r in rows:
        print("%-12.6g %-12.4e %-12.4e %-12.4e" % (
            r["time"], r["U_L2"], r["ke_relerr"],
            (r["pCentre"] - r["pCentre_exact"]) / r["pCentre_exact"]))
    print("acoustic noise %.6e (mean-free %.6e) over %d times" % (noise, noise_free, len(rows)))
    if not a.case:
        return 0

    folder = os.path.join(a.case, "postProcessing", a.measures)
    try:
        with open(os.path.join(folder, "errors.csv")) as f:
            theirs = list(csv.DictReader(f))
        with open(os.path.join(folder, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        fail("%s: %s" % (folder, e))
    bad = 0
    if len(theirs) != len(rows):
        print("MISMATCH times: %d files here, %d rows in errors.csv" % (len(rows), len(theirs)))
        bad += 1
    for r in rows:
        match = [w for w in theirs if abs(float(w["time"]) - r["time"]) <= TIME_TOL]
        if not match:
            print("MISMATCH t = %.17g: no row in errors.csv" % r["time"])
            bad += 1
            continue
        w = match[0]
        for key, floor in (("U_L2", U_ABS_TOL), ("ke_relerr", KE_ABS_TOL)):
            ok = within(r[key], float(w[key]), REL_TOL, floor)
            bad += not ok
            print("%s t = %-8.6g %-9s independent %.6e wctgv %.6e%s" % (
                "ok      " if ok else "MISMATCH", r["time"], key, r[key], float(w[key]),
                relative(r[key], float(w[key]))))
    for key, ours in (("acousticNoise", noise), ("acousticNoiseMeanFree", noise_free)):
        if key not in summary:
            print("MISMATCH %s missing from summary.json" % key)
            bad += 1
            continue
        ok = within(ours, float(summary[key]), REL_TOL, 0.0)
        bad += not ok
        print("%s %s independent %.6e wctgv %.6e%s" % (
            "ok      " if ok else "MISMATCH", key, ours, float(summary[key]),
            relative(ours, float(summary[key]))))
    print("%d mismatch(es)" % bad if bad else "all within tolerance")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
