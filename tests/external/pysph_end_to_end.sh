#!/bin/sh
# PySPH end to end: wctgv exports the WC-TGV state, PySPH (Debian's python3-pysph) runs it, wctgv
# measures PySPH's own output, and tests/external/independent_check.py recomputes the noise,
# U_L2 and kinetic-energy error from the same files with numpy and h5py alone (no wctgv code):
# the two must agree to 1%. Both initial states (wc, classic), 24^2, Mach 0.1, inviscid, t = 0.2.
#
#   tests/external/pysph_end_to_end.sh path/to/wctgv
#
# Exit 77 (CTest SKIP_RETURN_CODE) where PySPH or h5py is missing. About 24 s once PySPH's compiled
# code is cached in ~/.pysph; the first run compiles the scheme's generated code first (18-48 s,
# most of a 70 s cold run on the 2 shared cores). PYSPH_SCHEME picks another of the application's
# schemes (wcsph, edac, edac-tvf, tvf).
set -eu

WCTGV=${1:?usage: pysph_end_to_end.sh path/to/wctgv}
PY=/usr/bin/python3
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
SCHEME=${PYSPH_SCHEME:-edac-tvf}
CELLS=24
MACH=0.1

if ! "$PY" -c "import pysph, h5py" 2>/dev/null; then
  echo "skipped: PySPH (python3-pysph, python3-h5py) is not installed"
  exit 77
fi

WORK=$(mktemp -d "${TMPDIR:-/tmp}/wctgv-pysph.XXXXXX")
trap 'rm -rf "$WORK"' EXIT INT TERM

for START in wc classic; do
  CASE=$WORK/$START
  "$WCTGV" init "$CASE" --cells $CELLS --mach $MACH --reynolds inf --init $START \
    --end-time 0.2 --write-interval 0.05
  "$WCTGV" export "$CASE" --format csv --output "$WORK/$START.csv"
  "$PY" "$ROOT/examples/pysph/wctgv_pysph.py" --state "$WORK/$START.csv" --scheme "$SCHEME" \
    --mach $MACH --reynolds inf --end-time 0.2 --write-interval 0.05 --output "$WORK/$START-out"
  "$WCTGV" errors "$CASE" --particles "$WORK/$START-out" --format pysph
  "$PY" "$HERE/independent_check.py" "$WORK/$START-out" --mach $MACH --reynolds inf \
    --start $START --cells $CELLS --case "$CASE"
done
echo "pysph end to end: wctgv's measures of $SCHEME equal the independent ones to 1% (wc, classic)"
