#!/usr/bin/env bash
# Verification of the Lagrangian SPH (`sph { motion lagrangian; }` alone, its preset), Mach 0.1,
# measured from the particle files as `wctgv sph` writes them:
# - inviscid 32^2 to t = 5: the vortex kept (measured ke -3.8%, U_L2 1.6e-2 at t = 5), and the
#   particles moved with it;
# - Re 100, t = 0.5 against the spectral reference, 32^2 and 64^2: U_L2 converges (measured
#   1.14e-3 -> 1.33e-4, order 3.1; 1.49e-5 at 128^2, docs/sph.md).
set -euo pipefail
# wctgv: $WCTGV (CTest gives it), else the build the scripts find.
source "$(dirname "$0")/../../scripts/lib/build-dir.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# A case whose sph block is `motion lagrangian;` alone, as a new user writes it.
lagrangian_case() {
  local dir=$1; shift
  "$wctgv" init "$dir" "$@" >/dev/null
  python3 - "$dir/system/wctgvDict" <<'PY'
import re, sys
p = sys.argv[1]
t = open(p).read()
t = re.sub(r"\nsph\n\{.*?\n\}\n", "\nsph\n{\n    motion lagrangian;\n}\n", t, flags=re.S)
open(p, "w").write(t)
PY
}

latest() {  # CASE DIR NORM: the norm at the latest time of its errors.csv
  python3 - "$1" "$2" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print(rows[-1][sys.argv[2]])
PY
}

lagrangian_case "$work/long" --cells 32 --mach 0.1 --reynolds inf --end-time 5 --write-interval 1
"$wctgv" sph "$work/long" --threads 2 | head -1
csv=$work/long/postProcessing/wctgv-sph/errors.csv
ke=$(latest "$csv" ke_relerr); u=$(latest "$csv" U_L2)
echo "inviscid 32^2, t = 5: ke_relerr $ke, U_L2 $u"
python3 -c "import sys; ke, u = $ke, $u; sys.exit(0 if abs(ke) < 0.09 and u < 0.035 else 1)" ||
  { echo "FAIL: the Lagrangian long run lost the vortex (|ke| < 0.09, U_L2 < 0.035)"; exit 1; }

# The particles move with the flow: at t = 1 their RMS displacement from the lattice sites is that
# of exact tracers of the vortex from the same sites (measured 0.992 of it at 32^2), not pinned.
/usr/bin/python3 - "$work/long/sph/1/particles" 32 <<'PY'
import sys, numpy as np
path, n = sys.argv[1], int(sys.argv[2])
raw = open(path, "rb").read()
head = raw[:raw.index(b"\n")].decode().split()
count, t, fields = int(head[3]), float(head[5]), head[7:head.index("float64")]
data = np.frombuffer(raw[raw.index(b"\n") + 1:], dtype="<f8")[:count * len(fields)]
f = dict(zip(fields, data.reshape(len(fields), count)))
i, j = np.meshgrid(np.arange(n), np.arange(n))
x0, y0 = ((i + 0.5) / n).ravel(), ((j + 0.5) / n).ravel()
vel = lambda x, y: (np.sin(2 * np.pi * x) * np.cos(2 * np.pi * y),
                    -np.cos(2 * np.pi * x) * np.sin(2 * np.pi * y))
x, y, steps = x0.copy(), y0.copy(), 1000
h = t / steps
for _ in range(steps):  # RK4 on the inviscid vortex's velocity
    a = vel(x, y); b = vel(x + h / 2 * a[0], y + h / 2 * a[1])
    c = vel(x + h / 2 * b[0], y + h / 2 * b[1]); d = vel(x + h * c[0], y + h * c[1])
    x, y = x + h / 6 * (a[0] + 2 * b[0] + 2 * c[0] + d[0]), y + h / 6 * (a[1] + 2 * b[1] + 2 * c[1] + d[1])
near = lambda d: d - np.round(d)  # the periodic image nearest the site
rms = lambda dx, dy: np.sqrt(np.mean(near(dx) ** 2 + near(dy) ** 2))
ratio = rms(f["x"] - x0, f["y"] - y0) / rms(x - x0, y - y0)
print(f"t = {t}: RMS displacement {ratio:.3f} of exact tracers'")
if abs(ratio - 1) > 0.15:
    sys.exit("FAIL: the particles do not move with the flow (within 15% of the tracers')")
PY

prev=""
for n in 32 64; do
  lagrangian_case "$work/re$n" --cells $n --mach 0.1 --reynolds 100 --end-time 0.5 --write-interval 0.5
  "$wctgv" sph "$work/re$n" --threads 2 --against spectral | head -1
  e=$(latest "$work/re$n/postProcessing/wctgv-sph-spectral/errors.csv" U_L2)
  echo "Re 100, ${n}^2, t = 0.5: U_L2 $e against the spectral reference"
  if [ -n "$prev" ]; then
    python3 -c "import math, sys; o = math.log2($prev / $e); print('order', round(o, 2)); sys.exit(0 if o > 2.5 and $e < 2e-4 else 1)" ||
      { echo "FAIL: Re 100 convergence (order > 2.5, U_L2 < 2e-4 at 64^2)"; exit 1; }
  fi
  prev=$e
done
echo "ok"
