#!/usr/bin/env python3
"""Render the report of a wctgv study: figures, report.md, index.html and summary.json.

    python3 scripts/report.py STUDY_DIR OUT_DIR

Called by `wctgv report STUDY_DIR` after it has written the contour data to OUT_DIR/data/.
Reads STUDY_DIR/summary.json and STUDY_DIR/results.csv (and OUT_DIR/data/contours.json when
the study asks for contours). Exit status: 0 success; 3 a bad input (one line on stderr, the
toolkit's input-error code); 2 a wrong command line; 1 a figure failed to render (the rest of
the report is still written); 4 numpy/matplotlib missing.

The work is done by the package wctgv_report/ beside this file (its __init__ lists the modules).
"""
import os
import sys
import traceback

try:
    import numpy  # noqa: F401
    import matplotlib

    matplotlib.use("Agg")  # headless: the report runs on build machines without a display
    import matplotlib.pyplot as plt
except ImportError as missing:
    # `python3` on PATH may be a pyenv/venv interpreter without Debian's python3-matplotlib,
    # while /usr/bin/python3 has it: retry there once rather than fail the whole report.
    system = "/usr/bin/python3"
    if (os.environ.get("WCTGV_REPORT_REEXEC") != "1" and os.path.exists(system)
            and os.path.realpath(sys.executable) != os.path.realpath(system)):
        os.environ["WCTGV_REPORT_REEXEC"] = "1"
        os.execv(system, [system] + sys.argv)
    print(f"report.py: error: {missing}: needs python3-numpy and python3-matplotlib "
          "(apt-get install -y python3-matplotlib python3-numpy)", file=sys.stderr)
    sys.exit(4)

# The package lies beside this file, wherever the scripts are (source tree or WCTGV_SCRIPTS_DIR).
sys.dont_write_bytecode = True  # nothing written into the scripts directory (source or installed)
sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from wctgv_report.figures import RENDER, Section  # noqa: E402
from wctgv_report.findings import key_findings  # noqa: E402
from wctgv_report.inputs import INPUT_ERROR, InputError, Study  # noqa: E402
from wctgv_report.rendering import write_html, write_markdown, write_summary  # noqa: E402


def main(argv):
    if len(argv) != 3:
        print("report.py: error: usage: report.py STUDY_DIR OUT_DIR", file=sys.stderr)
        return 2
    study_arg, out_dir = argv[1], argv[2]
    try:
        study = Study(study_arg, out_dir)
        os.makedirs(os.path.join(out_dir, "figures"), exist_ok=True)
        sections, broken = [], []
        for name in study.figures:
            sec = Section(name)
            if name not in RENDER:
                sec.note = f"Unknown figure \"{name}\": not rendered."
                print(f"report.py: warning: unknown figure \"{name}\"", file=sys.stderr)
            else:
                try:
                    RENDER[name](study, sec)
                except InputError:
                    raise
                except Exception as bug:  # a bug in one figure must not lose the whole report
                    traceback.print_exc()
                    plt.close("all")
                    sec.file, sec.note = None, f"Figure failed to render: {bug!r}."
                    broken.append(name)
            if sec.file is None:
                # A figure skipped now must not leave an earlier run's PNG behind.
                stale = os.path.join(out_dir, "figures", name + ".png")
                if name in RENDER and os.path.exists(stale):
                    os.unlink(stale)
            sections.append(sec)
        findings = key_findings(study, sections)
        write_markdown(study, findings, sections)
        write_html(study, findings, sections)
        write_summary(study, findings, sections)
    except InputError as err:
        print(f"report.py: error: {err}", file=sys.stderr)
        return INPUT_ERROR
    if broken:
        print(f"report.py: error: figures failed to render: {', '.join(broken)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
