#!/usr/bin/env bash
# A tiny study end to end with the real solvers (issue 6's test): cases made, both solvers run,
# the report written with every plot present and non-empty, the summary's numbers equal to the
# errors.csv ones, a second run reusing the finished runs, and the --emit-jobs list run by
# xargs giving the same results. Usage: study_end_to_end.sh WCTGV
set -u
wctgv=$1
python=/usr/bin/python3
[ -x "$python" ] || python=python3
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cat >"$tmp/tiny.dict" <<'EOF'
name    tiny;
scene   { mach 0.1; reynolds 100; endTime 0.1; writeInterval 0.05; sph { shifting true; } }
vary    { cells (16 32); initialState (classic wc); }
solvers (openfoam sph);
figures (ke centrePressure convergence workPrecision stability contours);
EOF

"$wctgv" study "$tmp/tiny.dict" "$tmp/s" --cores 2 >"$tmp/first.log" 2>&1 ||
  fail "study: $(cat "$tmp/first.log")"
grep -q "4 cases, 8 runs to make" "$tmp/first.log" || fail "first run: $(cat "$tmp/first.log")"
[ "$(ls "$tmp/s/cases" | wc -l)" -eq 4 ] || fail "expected 4 case directories"
for c in "$tmp"/s/cases/*; do
  for r in wctgv wctgv-sph; do
    grep -q "^status *ok;" "$c/postProcessing/$r/run" || fail "$c/postProcessing/$r/run: not ok"
  done
done

"$wctgv" report "$tmp/s" >"$tmp/report.log" 2>&1 || fail "report: $(cat "$tmp/report.log")"
for f in index.html report.md summary.json; do
  [ -s "$tmp/s/report/$f" ] || fail "report/$f missing or empty"
done

# Every figure the spec asks for is there and non-empty, the html embeds them, and each
# summary number is the errors.csv one.
"$python" - "$tmp/s" <<'EOF' || fail "summary checks"
import csv, json, math, os, sys
d = sys.argv[1]
summary = json.load(open(os.path.join(d, "summary.json")))
report = json.load(open(os.path.join(d, "report", "summary.json")))
html = open(os.path.join(d, "report", "index.html")).read()
figures = {f["name"]: f for f in report["figures"]}
for name in summary["figures"]:
    f = figures.get(name)
    assert f and f.get("file"), f"figure {name} not rendered: {f}"
    path = os.path.join(d, "report", f["file"])
    assert os.path.getsize(path) > 1000, f"{path} is empty"
assert html.count("data:image/png;base64,") >= len(summary["figures"]), "html lacks embedded plots"
rows = 0
for run in summary["runs"]:
    assert run["status"] == "ok", run
    table = list(csv.DictReader(open(os.path.join(d, run["errorsCsv"]))))
    rows += len(table)
    for key, value in table[-1].items():
        want = float(value)
        got = run["latest"][key]
        assert (got is None and not math.isfinite(want)) or got == want, (run["case"], key, got, want)
results = list(csv.DictReader(open(os.path.join(d, "results.csv"))))
assert len(results) == rows, (len(results), rows)
assert any(o["solver"] == "sph (eulerian)" for o in summary["orders"]), "no SPH orders (its scheme named)"
assert any(o["solver"] == "sonicLiquidFoam" for o in summary["orders"]), "no OpenFOAM orders"
print(f"{len(summary['runs'])} runs, {rows} rows, {len(summary['figures'])} figures checked")
EOF

# --contour-case picks the case the contours show; a name not in the study is refused.
"$wctgv" report "$tmp/s" --contour-case cells-16_initialState-classic >"$tmp/report2.log" 2>&1 ||
  fail "report --contour-case: $(cat "$tmp/report2.log")"
grep -q '"case": "cells-16_initialState-classic"' "$tmp/s/report/data/contours.json" ||
  fail "contour case not chosen: $(cat "$tmp/s/report/data/contours.json")"
err=$("$wctgv" report "$tmp/s" --contour-case nosuch 2>&1 >/dev/null)
[ $? -eq 2 ] && [[ "$err" == *"--contour-case nosuch: expected a case of the study"*"cells-32_initialState-wc"* ]] ||
  fail "bad --contour-case: $err"

before=$(stat -c %Y "$tmp"/s/cases/*/postProcessing/*/run | sort | md5sum)
"$wctgv" study "$tmp/tiny.dict" "$tmp/s" >"$tmp/second.log" 2>&1 || fail "rerun: $(cat "$tmp/second.log")"
grep -q "0 runs to make (all finished)" "$tmp/second.log" || fail "rerun ran again: $(cat "$tmp/second.log")"
[ "$before" = "$(stat -c %Y "$tmp"/s/cases/*/postProcessing/*/run | sort | md5sum)" ] ||
  fail "rerun rewrote finished runs"

# A half-finished run (its record removed, as after an interrupt) is the only one made again.
rm "$tmp/s/cases/cells-16_initialState-wc/postProcessing/wctgv-sph/run"
"$wctgv" study "$tmp/tiny.dict" "$tmp/s" >"$tmp/third.log" 2>&1 || fail "resume: $(cat "$tmp/third.log")"
grep -q "4 cases, 1 runs to make" "$tmp/third.log" || fail "resume: $(cat "$tmp/third.log")"

# Another spec on a copy of the study: the cases of an unchanged scene keep their finished runs
# (nothing is run again), the others are removed, or kept aside with --keep.
cp -r "$tmp/s" "$tmp/s2"
sed 's/initialState (classic wc)/initialState (wc)/' "$tmp/tiny.dict" >"$tmp/other.dict"
before=$(stat -c %Y "$tmp"/s2/cases/*_initialState-wc/postProcessing/*/run | sort | md5sum)
"$wctgv" study "$tmp/other.dict" "$tmp/s2" --keep >"$tmp/other.log" 2>&1 || fail "another spec: $(cat "$tmp/other.log")"
grep -q "another spec: 2 case(s) of an unchanged scene kept with their runs, 0 to make, 2 moved to" "$tmp/other.log" ||
  fail "another spec: $(cat "$tmp/other.log")"
grep -q "2 cases, 0 runs to make (all finished)" "$tmp/other.log" || fail "another spec ran again: $(cat "$tmp/other.log")"
[ "$before" = "$(stat -c %Y "$tmp"/s2/cases/*/postProcessing/*/run | sort | md5sum)" ] ||
  fail "another spec rewrote the finished runs of unchanged scenes"
[ "$(ls "$tmp/s2/kept" | wc -l)" -eq 2 ] || fail "--keep: expected the 2 classic cases in kept/"
rm -rf "$tmp/s2"

# The job list, as GNU parallel or a Slurm array would run it, then a collecting rerun.
"$wctgv" study "$tmp/tiny.dict" "$tmp/j" --emit-jobs >"$tmp/emit.log" 2>&1 || fail "emit: $(cat "$tmp/emit.log")"
[ "$(wc -l <"$tmp/j/jobs.txt")" -eq 8 ] || fail "expected 8 jobs: $(cat "$tmp/j/jobs.txt")"
xargs -P 2 -I{} sh -c '{} >/dev/null' <"$tmp/j/jobs.txt" || fail "a job failed"
"$wctgv" study "$tmp/tiny.dict" "$tmp/j" >"$tmp/collect.log" 2>&1 || fail "collect: $(cat "$tmp/collect.log")"
grep -q "0 runs to make (all finished)" "$tmp/collect.log" || fail "collect ran jobs: $(cat "$tmp/collect.log")"
# Same numbers as the study's own pool (the wall and CPU times aside): runs are reproducible.
cut -d, -f1-3,6- "$tmp/s/results.csv" | sort >"$tmp/a.csv"
cut -d, -f1-3,6- "$tmp/j/results.csv" | sort >"$tmp/b.csv"
cmp -s "$tmp/a.csv" "$tmp/b.csv" || fail "job-list results differ from the pool's: $(diff "$tmp/a.csv" "$tmp/b.csv" | head -4)"
# A decomposed OpenFOAM run (processes 2: decomposePar, mpirun) measures as the serial one does.
cp -r "$tmp/s/cases/cells-16_initialState-wc" "$tmp/mpi"
"$wctgv" run-case "$tmp/mpi" --solver openfoam --processes 2 >"$tmp/mpi.log" 2>&1 ||
  fail "mpi run: $(cat "$tmp/mpi.log")"
[ -d "$tmp/mpi/processor1" ] || fail "the mpi run was not decomposed"
"$python" - "$tmp/s/cases/cells-16_initialState-wc" "$tmp/mpi" <<'EOF' || fail "mpi results differ"
import csv, sys
a, b = (list(csv.DictReader(open(d + "/postProcessing/wctgv/errors.csv"))) for d in sys.argv[1:])
assert len(a) == len(b) == 3, (len(a), len(b))
for ra, rb in zip(a, b):
    for k in ("U_L2", "p_L2", "omega_L2"):
        assert abs(float(ra[k]) - float(rb[k])) <= 1e-6 * abs(float(ra[k])) + 1e-12, (k, ra[k], rb[k])
EOF
# Ctrl-C during a study: it passes the signal on, stops with exit 130 leaving no record for an
# unfinished run, and a rerun makes just those and finishes.
sed 's/endTime 0.1; writeInterval 0.05;/endTime 2; writeInterval 0.5;/; s/cells (16 32)/cells (32)/' \
  "$tmp/tiny.dict" >"$tmp/long.dict"
"$wctgv" study "$tmp/long.dict" "$tmp/i" --cores 2 >"$tmp/int.log" 2>&1 &
pid=$!
for _ in $(seq 100); do
  [ -n "$(ls "$tmp"/i/cases/*/log.sonicLiquidFoam 2>/dev/null)" ] && break
  sleep 0.1
done
sleep 1
kill -INT "$pid"
wait "$pid"
rc=$?
[ "$rc" -eq 130 ] || fail "interrupted study: exit $rc (expected 130): $(cat "$tmp/int.log")"
grep -q "study: interrupted by SIGINT" "$tmp/int.log" || fail "interrupted study said: $(cat "$tmp/int.log")"
[ ! -e "$tmp/i/.lock" ] || fail "the interrupted study left its lock: $(cat "$tmp/i/.lock")"
unfinished=$(for c in "$tmp"/i/cases/*; do for r in wctgv wctgv-sph; do
  [ -e "$c/postProcessing/$r/run" ] || echo "$c $r"; done; done | wc -l)
[ "$unfinished" -ge 1 ] || fail "every run finished before the interrupt"
"$wctgv" study "$tmp/long.dict" "$tmp/i" >"$tmp/resume.log" 2>&1 || fail "resume: $(cat "$tmp/resume.log")"
grep -q "2 cases, $unfinished runs to make" "$tmp/resume.log" || fail "resume: $(cat "$tmp/resume.log")"
[ "$(grep -l "^status *ok;" "$tmp"/i/cases/*/postProcessing/*/run | wc -l)" -eq 4 ] ||
  fail "after the resume not every run is ok"
echo "study end to end: ok"
