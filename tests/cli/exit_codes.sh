#!/usr/bin/env bash
# The executable as a script sees it: each failure kind has its exit code and a one-line message
# on stderr, and a failed init leaves nothing behind. Usage: exit_codes.sh WCTGV [--openfoam]
# (--openfoam: only the part that runs OpenFOAM, which CTest labels openfoam)
set -u
wctgv=$1
openfoam=${2:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0

# expect CODE STDERR_SUBSTRING -- ARGS...
expect() {
  local code=$1 needle=$2
  shift 3
  local err rc
  err=$("$wctgv" "$@" 2>&1 >/dev/null)
  rc=$?
  if [ "$rc" -ne "$code" ] || [[ "$err" != *"$needle"* ]] || [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ]; then
    echo "FAIL: wctgv $*: exit $rc (expected $code), stderr: $err"
    failed=$((failed + 1))
  else
    passed=$((passed + 1))
  fi
}

if [ "$openfoam" != --openfoam ]; then
expect 2 "mach: expected a value in (0, 1), got 2" -- init "$tmp/a" --mach 2
expect 2 "--solver: expected sonicLiquidFoam or rhoPimpleFoam, got 'pisoFoam'" -- init "$tmp/a" --solver pisoFoam
expect 2 "cells: expected N in [4, 65536], got 2" -- init "$tmp/a" --cells 2
expect 2 "--viscous: expected viscous form D, N or K, got 'Q'" -- solution --viscous Q
[ -e "$tmp/a" ] && { echo "FAIL: a rejected init left $tmp/a"; failed=$((failed + 1)); }

"$wctgv" init "$tmp/b" --cells 8 >/dev/null || { echo "FAIL: init b"; failed=$((failed + 1)); }
echo mine > "$tmp/b/notes"
expect 4 "exists and is not empty; pass --force to replace it" -- init "$tmp/b" --cells 8
[ -f "$tmp/b/notes" ] || { echo "FAIL: the user's file was removed"; failed=$((failed + 1)); }
touch "$tmp/file"
expect 4 "cannot create directory" -- init "$tmp/file/case" --cells 8
[ "$(ls -A "$tmp" | wc -l)" -eq 2 ] || { echo "FAIL: leftovers: $(ls -A "$tmp")"; failed=$((failed + 1)); }
else

# A relative CASE, as a user types it: the log and the solver both find the case.
"$wctgv" init "$tmp/rel" --cells 8 --end-time 0.05 --write-interval 0.05 >/dev/null
if (cd "$tmp" && WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam} "$wctgv" run-case rel --solver openfoam >/dev/null 2>&1) &&
  [ -s "$tmp/rel/log.sonicLiquidFoam" ] && [ -f "$tmp/rel/postProcessing/wctgv/errors.csv" ]; then
  passed=$((passed + 1))
else
  echo "FAIL: run-case with a relative CASE"
  failed=$((failed + 1))
fi
rm -rf "$tmp/rel"
fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
