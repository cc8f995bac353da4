#!/usr/bin/env bash
# Verification of the Lagrangian SPH (`sph { motion lagrangian; }` alone, its preset), Mach 0.1,
# measured from the particle files as `wctgv sph` writes them:
# - inviscid 32^2 to t = 5: the vortex kept (measured ke -7.6%, U_L2 3.5e-2 at t = 5);
# - Re 100, t = 0.5 against the spectral reference, 32^2 and 64^2: U_L2 falls (measured 8.0e-4
#   -> 4.8e-4, order 0.75: far short of second order, docs/sph.md says which terms hold it).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
wctgv=${WCTGV:-$here/${WCTGV_BUILD_DIR:-build}/src/wctgv}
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
python3 -c "import sys; ke, u = $ke, $u; sys.exit(0 if abs(ke) < 0.1 and u < 0.05 else 1)" ||
  { echo "FAIL: the Lagrangian long run lost the vortex (|ke| < 0.1, U_L2 < 0.05)"; exit 1; }

prev=""
for n in 32 64; do
  lagrangian_case "$work/re$n" --cells $n --mach 0.1 --reynolds 100 --end-time 0.5 --write-interval 0.5
  "$wctgv" sph "$work/re$n" --threads 2 --against spectral | head -1
  e=$(latest "$work/re$n/postProcessing/wctgv-sph-spectral/errors.csv" U_L2)
  echo "Re 100, ${n}^2, t = 0.5: U_L2 $e against the spectral reference"
  if [ -n "$prev" ]; then
    python3 -c "import math, sys; o = math.log2($prev / $e); print('order', round(o, 2)); sys.exit(0 if o > 0.6 and $e < 6e-4 else 1)" ||
      { echo "FAIL: Re 100 convergence (order > 0.6, U_L2 < 6e-4 at 64^2)"; exit 1; }
  fi
  prev=$e
done
echo "ok"
