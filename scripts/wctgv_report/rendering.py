"""The report's pages: report.md, index.html (figures embedded) and summary.json, from the
same sections and findings."""
import base64
import html
import json
import os
import re

from .findings import NO_FINDINGS, definitions, findings_table
from .glance import checks_line, checks_table, glance_table
from .outputs import atomic_write

# The benchmark's figure: right under "At a glance", before the findings that discuss it.
BENCHMARK_FIGURE = "centrePressure"
GLANCE_INTRO = ("Each solver's answers to the benchmark, beside the study's expectation where "
                "it has one: the wc start's noise over the classic one's at the finest "
                "resolution (the benchmark expects about Ma), the wc start's observed order of "
                "the velocity error, the largest kinetic-energy change from t = 0, and how many "
                "runs stayed accurate.")


def ordered(sections):
    """The benchmark's figure first, the others in the study's order."""
    return ([s for s in sections if s.name == BENCHMARK_FIGURE] +
            [s for s in sections if s.name != BENCHMARK_FIGURE])


def made_by(study):
    return (f"Made by `{study.command_line()}` from the study run by `{study.command}`.")


def md_findings(study, findings, sections):
    if not findings:
        return [f"*{NO_FINDINGS}*", ""]
    out = []
    for n, f in enumerate(findings, 1):
        out.append(f"{n}. {f.sentence}" + (f" *Caveat: {f.caveat}*" if f.caveat else ""))
    out += ["", "### Definitions", ""]
    out += [f"- **{t}**: {d}" for t, d in definitions(study, findings, sections)]
    out += ["", "### The findings in numbers", "", findings_table(findings).markdown(), ""]
    return out


def md_section(study, sec):
    out = [f"## {sec.title}", ""]
    if sec.file:
        out += [f"![{sec.name}]({sec.file})", ""]
    if sec.note:
        out += [f"*{sec.note}*", ""]
    if sec.table is not None and sec.table.rows:
        out += [sec.table.markdown(), ""]
    return out + [made_by(study), ""]


def write_markdown(study, findings, sections):
    secs = ordered(sections)
    first = [s for s in secs[:1] if s.name == BENCHMARK_FIGURE]
    out = [f"# {study.title}", "", "## At a glance", "", GLANCE_INTRO, "",
           glance_table(study).markdown(), "", checks_line(study) +
           (" See [Checks](#checks)." if study.checks else ""), "",
           f"Study `{study.name}`, run by `{study.command}`; report by `{study.command_line()}`.",
           ""]
    for sec in first:
        out += md_section(study, sec)
    out += ["## Key findings", ""] + md_findings(study, findings, sections)
    for sec in secs[len(first):]:
        out += md_section(study, sec)
    if study.checks:
        out += ["## Checks", "", checks_line(study), "", checks_table(study).markdown(), ""]
    atomic_write(os.path.join(study.out, "report.md"), "\n".join(out))


CSS = """body{font-family:system-ui,sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;
color:#222;line-height:1.45}h1{font-size:1.6em}h2{border-bottom:1px solid #ddd;padding-bottom:.2em;
margin-top:2em}table{border-collapse:collapse;margin:.8em 0;font-size:.88em}
th,td{border:1px solid #ccc;padding:.25em .6em;text-align:left}th{background:#f2f2f2}
td.n{text-align:right;font-variant-numeric:tabular-nums}
tr:nth-child(even) td{background:#fafafa}img{max-width:100%;border:1px solid #eee}
code{background:#f4f4f4;padding:0 .25em}.note{color:#a15c00;font-style:italic}
.made{color:#666;font-size:.85em}ol.findings li{margin:.5em 0}
.caveat{color:#7a4a00}.caveat b{font-weight:600}dl.defs dt{font-weight:600;margin-top:.4em}
dl.defs dd{margin-left:1.5em}.pass{color:#1a7f37;font-weight:600}.fail{color:#c62828;font-weight:700}"""


def marked(table_html):
    """A table's pass and FAIL marks coloured (the word says it too: for md and screen readers)."""
    table_html = re.sub(r": (pass|FAIL)(?=[;<])",
                        lambda m: f": <span class=\"{m.group(1).lower()}\">{m.group(1)}</span>",
                        table_html)
    return re.sub(r"<td>(pass|FAIL)</td>",
                  lambda m: f"<td class=\"{m.group(1).lower()}\">{m.group(1)}</td>", table_html)


def html_findings(study, findings, sections):
    e = html.escape
    if not findings:
        return [f"<p class=\"note\">{NO_FINDINGS}</p>"]
    out = ["<ol class=\"findings\" id=\"findings\">"]
    for f in findings:
        cav = f"<br><span class=\"caveat\"><b>Caveat:</b> {e(f.caveat)}</span>" if f.caveat else ""
        out.append(f"<li>{e(f.sentence)}{cav}</li>")
    out.append("</ol><h3>Definitions</h3><dl class=\"defs\">")
    out += [f"<dt>{e(t)}</dt><dd>{e(d)}</dd>" for t, d in definitions(study, findings, sections)]
    out += ["</dl>", "<h3>The findings in numbers</h3>", findings_table(findings).html()]
    return out


def html_section(study, sec):
    e = html.escape
    out = [f"<h2 id=\"{e(sec.name)}\">{e(sec.title)}</h2>"]
    if sec.file:
        with open(os.path.join(study.out, sec.file), "rb") as f:
            b64 = base64.b64encode(f.read()).decode("ascii")
        out.append(f"<img alt=\"{e(sec.name)}\" src=\"data:image/png;base64,{b64}\">")
    if sec.note:
        out.append(f"<p class=\"note\">{e(sec.note)}</p>")
    if sec.table is not None and sec.table.rows:
        out.append(sec.table.html())
    out.append(f"<p class=\"made\">Made by <code>{e(study.command_line())}</code> from the "
               f"study run by <code>{e(study.command)}</code>.</p>")
    return out


def write_html(study, findings, sections):
    e = html.escape
    secs = ordered(sections)
    first = [s for s in secs[:1] if s.name == BENCHMARK_FIGURE]
    link = " See <a href=\"#checks\">Checks</a>." if study.checks else ""
    out = ["<!DOCTYPE html>", "<html lang=\"en\"><head><meta charset=\"utf-8\">",
           f"<title>{e(study.title)}</title><style>{CSS}</style></head><body>",
           f"<h1>{e(study.title)}</h1>",
           "<h2 id=\"at-a-glance\">At a glance</h2>",
           f"<p>{e(GLANCE_INTRO)}</p>", marked(glance_table(study).html()),
           f"<p class=\"checks\">{e(checks_line(study))}{link}</p>",
           f"<p class=\"made\">Study <code>{e(study.name)}</code>, run by "
           f"<code>{e(study.command)}</code>; report by <code>{e(study.command_line())}</code>."
           "</p>"]
    for sec in first:
        out += html_section(study, sec)
    out += ["<h2 id=\"key-findings\">Key findings</h2>"] + html_findings(study, findings, sections)
    for sec in secs[len(first):]:
        out += html_section(study, sec)
    if study.checks:
        out += ["<h2 id=\"checks\">Checks</h2>", f"<p>{e(checks_line(study))}</p>",
                marked(checks_table(study).html())]
    out.append("</body></html>")
    atomic_write(os.path.join(study.out, "index.html"), "\n".join(out) + "\n")


def write_summary(study, findings, sections):
    doc = {"study": study.name, "command": study.command, "reportCommand": study.command_line(),
           "atAGlance": glance_table(study).json(),
           "checks": study.checks,
           "keyFindings": [f.json() for f in findings],
           "definitions": [{"term": t, "text": d} for t, d in
                           definitions(study, findings, sections)],
           "figures": []}
    for sec in sections:
        t = sec.table.json() if sec.table is not None else {"columns": [], "rows": []}
        doc["figures"].append({"name": sec.name, "file": sec.file, "title": sec.title,
                               "columns": t["columns"], "rows": t["rows"], "note": sec.note})
    atomic_write(os.path.join(study.out, "summary.json"),
                 json.dumps(doc, indent=2, allow_nan=False) + "\n")
