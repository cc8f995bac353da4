"""Numbers and tables as the report shows them: one formatter for markdown, html and json."""
import html
import math

from .values import finite, jsonable

KEY_SHORT = {"mach": "Ma", "reynolds": "Re", "cells": "N"}
DL = "[dimensionless]"


def fmt(v, none="—"):
    if v is None:
        return none
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        return f"{v:.4g}"
    if isinstance(v, (list, tuple)):
        return " / ".join(fmt(x, none) for x in v)
    return str(v)


def fmt_re(v):
    return fmt(v, none="inf")  # reynolds null means inviscid


def g4(v):
    """A number for a sentence: 4 significant digits (full precision stays in the files)."""
    return fmt(float(v)) if finite(v) else fmt(v)


def pct(v):
    if finite(v) and v == 0:
        return "0"
    return f"{100.0 * v:+.4g}%" if finite(v) else "nan"


def cells_text(n):
    return f"{fmt(n)}²" if finite(n) else "?"


class Table:
    """One table, rendered three ways from the same raw rows so md, html and json agree."""

    def __init__(self, columns, rows=None, none_as=None):
        self.columns = list(columns)
        self.rows = [list(r) for r in (rows or [])]
        self.none_as = none_as or {}  # column -> how a null is shown (e.g. Re: "inf")

    def add(self, *row):
        self.rows.append(list(row))

    def _cells(self, row):
        return [fmt(v, self.none_as.get(c, "—")) for c, v in zip(self.columns, row)]

    def markdown(self):
        def esc(s):
            return s.replace("|", "\\|").replace("\n", " ")
        out = ["| " + " | ".join(esc(c) for c in self.columns) + " |",
               "|" + "|".join("---" for _ in self.columns) + "|"]
        out += ["| " + " | ".join(esc(c) for c in self._cells(r)) + " |" for r in self.rows]
        return "\n".join(out)

    def html(self):
        head = "".join(f"<th>{html.escape(c)}</th>" for c in self.columns)
        def td(v, text):
            numeric = isinstance(v, (int, float)) and not isinstance(v, bool)
            return f"<td class=\"n\">{html.escape(text)}</td>" if numeric else \
                f"<td>{html.escape(text)}</td>"
        body = "".join("<tr>" + "".join(td(v, c) for v, c in zip(r, self._cells(r))) + "</tr>"
                       for r in self.rows)
        return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"

    def json(self):
        return {"columns": self.columns, "rows": jsonable(self.rows)}
