#!/usr/bin/python3
"""PySPH's own schemes on the weakly-compressible Taylor-Green vortex that wctgv exports.

    wctgv init CASE --cells 32 --mach 0.1 --reynolds inf --end-time 0.2 --write-interval 0.05
    wctgv export CASE --format csv --output state.csv
    /usr/bin/python3 wctgv_pysph.py --state state.csv --scheme edac-tvf --mach 0.1 \\
        --reynolds inf --end-time 0.2 --write-interval 0.05 --output OUT
    wctgv errors CASE --particles OUT --format pysph

Everything is dimensionless as in the exported file (L = U0 = rho0 = 1, c0 = 1/Ma, nu = 1/Re) on
the periodic unit square. The scheme set-up is that of PySPH's own taylor_green example, with the
scene's values in place of its constants:
  wcsph     WCSPHScheme, Tait's equation with gamma = 1 (linear: p = c0^2 (rho - 1), the scene's
            state equation), PEC integrator, artificial viscosity --alpha (default 0);
  edac      EDACScheme without background pressure (PySPH's "external flow" form);
  edac-tvf  EDACScheme with background pressure pb = rho0 c0^2: EDAC with the transport
            velocity, as PySPH's taylor_green runs it;
  tvf       TVFScheme (Adami's transport velocity; its pressure comes from the summation
            density, so it does not take the exported p).
The time step is PySPH's rule there, min(0.25 h/(c0 + U0), 0.125 h^2/nu), shortened so that it
divides --write-interval: files are written every pf = write-interval/dt steps, at the scene's
write times. Output is PySPH's own, untouched: OUT/wctgv_pysph_<step>.hdf5 (.npz without h5py),
wctgv_pysph.info, wctgv_pysph.log, profile_info.csv. The particle array is "fluid"; x, y, u, v,
p, rho, m and h are always among the saved properties.

Run it with Debian's Python (/usr/bin/python3, where python3-pysph lives). PySPH's own options
(--openmp, --kernel, ...) pass through (--tf, --dt, --pfreq override the values above); the
kernel defaults to WendlandQuintic (Wendland C2, support 2h), the kernel the exported h is
meant for.
"""

import argparse
import math
import os
import sys

import numpy as np

from pysph.base.kernels import WendlandQuintic
from pysph.base.nnps import DomainManager
from pysph.base.utils import get_particle_array
from pysph.solver.application import Application
from pysph.sph.scheme import SchemeChooser, TVFScheme, WCSPHScheme
from pysph.sph.wc.edac import EDACScheme

COLUMNS = ["x", "y", "u", "v", "p", "rho", "mass", "volume", "h"]
OUTPUT_PROPS = ["x", "y", "u", "v", "p", "rho", "m", "h"]
U0 = 1.0
RHO0 = 1.0
# The step may be shortened to divide the write interval; this much shorter is still "the same".
INTERVAL_TOLERANCE = 1e-9


class BadInput(Exception):
    pass


def read_state(path):
    """The exported particles as a dict of columns; BadInput naming the problem otherwise."""
    try:
        with open(path) as f:
            header = f.readline().strip()
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except OSError as e:
        raise BadInput("%s: cannot read the state: %s" % (path, e.strerror))
    except ValueError as e:
        raise BadInput("%s: expected numbers after the header: %s" % (path, e))
    if header.split(",") != COLUMNS:
        raise BadInput("%s:1: expected the header %s, found %r" % (path, ",".join(COLUMNS), header))
    if data.shape[1] != len(COLUMNS) or data.shape[0] == 0:
        raise BadInput("%s: expected rows of %d values, found %d x %d"
                       % (path, len(COLUMNS), data.shape[0], data.shape[1]))
    if not np.all(np.isfinite(data)):
        row = int(np.argwhere(~np.isfinite(data))[0][0])
        raise BadInput("%s:%d: NaN or Inf" % (path, row + 2))
    return {name: data[:, i].copy() for i, name in enumerate(COLUMNS)}


def parse_reynolds(text):
    if text.lower() in ("inf", "infinity"):
        return math.inf
    value = float(text)
    if not value > 0:
        raise ValueError("must be > 0 or inf")
    return value


class _HelpFormatter(argparse.RawDescriptionHelpFormatter,
                     argparse.ArgumentDefaultsHelpFormatter):
    pass


class WctgvTaylorGreen(Application):

    def _setup_argparse(self):
        super()._setup_argparse()
        # This file's own description (the flags' meaning, the output) ahead of PySPH's.
        self.arg_parse.description = __doc__ + self.arg_parse.description
        self.arg_parse.formatter_class = _HelpFormatter

    def add_user_options(self, group):
        group.add_argument(
            "--state", action="store", type=str, default=None, required=True,
            help="The initial state written by `wctgv export CASE --format csv` "
                 "(x,y,u,v,p,rho,mass,volume,h; dimensionless).")
        group.add_argument(
            "--mach", action="store", type=float, default=0.1,
            help="Mach number U0/c0 of the scene; c0 = 1/Ma.")
        group.add_argument(
            "--reynolds", action="store", type=str, default="inf",
            help="Reynolds number U0 L/nu of the scene, or inf: inviscid.")
        group.add_argument(
            "--end-time", action="store", type=float, dest="end_time", default=1.0,
            help="Dimensionless end time, units of L/U0.")
        group.add_argument(
            "--write-interval", action="store", type=float, dest="write_interval",
            default=0.05,
            help="Dimensionless time between written files; the time "
                 "step is shortened to divide it.")
        group.add_argument(
            "--output", action="store", type=str, default=None,
            help="Output directory (the same as PySPH's -d/--directory).")

    def _process_command_line(self):
        # PySPH makes the output directory before it hands over the options: a bad option or
        # state must not leave an empty one behind.
        out = os.path.abspath(self.options.output_dir)
        existed = os.path.isdir(out)
        try:
            super()._process_command_line()
        except BadInput as e:
            if not existed and os.path.isdir(out) and not os.listdir(out):
                os.rmdir(out)
            sys.exit("wctgv_pysph: %s" % e)

    def consume_user_options(self):
        o = self.options
        if not 0 < o.mach < 1:
            raise BadInput("--mach %g: expected a number in (0, 1)" % o.mach)
        if not (o.end_time > 0 and o.write_interval > 0):
            raise BadInput("--end-time %g, --write-interval %g: expected both > 0"
                           % (o.end_time, o.write_interval))
        try:
            re = parse_reynolds(o.reynolds)
        except ValueError as e:
            raise BadInput("--reynolds %s: %s" % (o.reynolds, e))
        self.state = read_state(o.state)
        n = self.state["x"].size
        cells = int(round(math.sqrt(n)))
        if cells * cells != n:
            raise BadInput("%s: %d particles, not an N x N lattice" % (o.state, n))
        self.c0 = 1.0 / o.mach
        self.nu = 0.0 if math.isinf(re) else 1.0 / re
        self.dx = 1.0 / cells
        self.h0 = float(np.mean(self.state["h"]))
        self.hdx = self.h0 / self.dx

        dt = 0.25 * self.h0 / (self.c0 + U0)
        if self.nu > 0:
            dt = min(dt, 0.125 * self.h0 ** 2 / self.nu)
        steps = max(1, math.ceil(o.write_interval / dt * (1.0 - INTERVAL_TOLERANCE)))
        self.dt = o.write_interval / steps
        self.pfreq = steps

    def create_scheme(self):
        # Placeholders; configure_scheme puts in the scene's values.
        c0 = 10.0
        wcsph = WCSPHScheme(["fluid"], [], dim=2, rho0=RHO0, c0=c0, h0=None, hdx=None,
                            nu=None, gamma=1.0, alpha=0.0, beta=0.0)
        edac = EDACScheme(["fluid"], [], dim=2, rho0=RHO0, c0=c0, nu=None, pb=0.0, h=None)
        edac_tvf = EDACScheme(["fluid"], [], dim=2, rho0=RHO0, c0=c0, nu=None, pb=1.0, h=None)
        tvf = TVFScheme(["fluid"], [], dim=2, rho0=RHO0, c0=c0, nu=None, p0=None, pb=None,
                        h0=None)
        return SchemeChooser(default="edac-tvf", wcsph=wcsph, edac=edac, tvf=tvf,
                             **{"edac-tvf": edac_tvf})

    def configure_scheme(self):
        name = self.options.scheme
        p0 = RHO0 * self.c0 ** 2
        s = self.scheme
        if name == "wcsph":
            s.configure(c0=self.c0, hdx=self.hdx, h0=self.h0, nu=self.nu)
        elif name == "edac":
            s.configure(c0=self.c0, h=self.h0, nu=self.nu, pb=0.0)
        elif name == "edac-tvf":
            s.configure(c0=self.c0, h=self.h0, nu=self.nu, pb=p0)
        elif name == "tvf":
            s.configure(c0=self.c0, p0=p0, pb=p0, nu=self.nu, h0=self.h0)
        s.configure_solver(kernel=WendlandQuintic(dim=2), tf=self.options.end_time,
                           dt=self.dt, pfreq=self.pfreq, adaptive_timestep=False)

    def create_domain(self):
        return DomainManager(xmin=0, xmax=1, ymin=0, ymax=1,
                             periodic_in_x=True, periodic_in_y=True)

    def create_particles(self):
        s = self.state
        fluid = get_particle_array(name="fluid", x=s["x"], y=s["y"], u=s["u"], v=s["v"],
                                   p=s["p"], rho=s["rho"], m=s["mass"], h=s["h"])
        self.scheme.setup_properties([fluid])
        if self.options.scheme == "tvf":
            fluid.V[:] = 1.0 / s["volume"]
        fluid.add_output_arrays(OUTPUT_PROPS)
        print("wctgv Taylor-Green :: %s, %d particles, h/dx %g, c0 %g, nu %g, dt %g, "
              "a file every %d steps" % (self.options.scheme, fluid.get_number_of_particles(),
                                        self.hdx, self.c0, self.nu, self.dt, self.pfreq))
        return [fluid]


def pysph_argv(argv):
    """--output DIR is PySPH's -d DIR."""
    out = []
    i = 0
    while i < len(argv):
        a = argv[i]
        if a == "--output" and i + 1 < len(argv):
            out += ["-d", argv[i + 1]]
            i += 2
            continue
        if a.startswith("--output="):
            out += ["-d", a[len("--output="):]]
        else:
            out.append(a)
        i += 1
    return out


if __name__ == "__main__":
    app = WctgvTaylorGreen(fname="wctgv_pysph")
    app.run(pysph_argv(sys.argv[1:]))
