"""One module per figure; RENDER maps summary.json's figure names (figures.txt) to their functions."""
import importlib
import os
import re


def _listed():
    """figures.txt's names and titles, in its order (the list `wctgv study` checks specs against)."""
    out = {}
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "figures.txt")) as f:
        for line in f:
            line = line.strip()
            if line and not line.startswith("#"):
                name, title = line.split(" ", 1)
                out[name] = title
    return out


FIGURES = _listed()  # name -> title; the order of the report follows summary.json's "figures"


class Section:
    """What one figure contributes: the PNG (or why not), its table, its key findings."""

    def __init__(self, name):
        self.name = name
        self.title = FIGURES.get(name, name)
        self.file = None
        self.table = None
        self.note = None
        self.findings = []


def _drawer(name):
    """The figure `name`'s function: fig_<snake name> in the module <snake name> beside this one
    (centrePressure: centre_pressure.fig_centre_pressure), so that figures.txt is the one list."""
    snake = re.sub(r"(?<!^)([A-Z])", r"_\1", name).lower()
    return getattr(importlib.import_module("." + snake, __name__), "fig_" + snake)


RENDER = {name: _drawer(name) for name in FIGURES}
