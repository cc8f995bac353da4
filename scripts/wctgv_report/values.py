"""Values as the study writes them: finite numbers, equality of parameter values, nulls for JSON,
and grouping runs by the values they share."""
import math

import numpy as np


def finite(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def num(v):
    """A float for plotting, nan for anything that is not a finite number."""
    return float(v) if finite(v) else math.nan


def same_value(a, b):
    if finite(a) and finite(b):
        return math.isclose(float(a), float(b), rel_tol=1e-9, abs_tol=1e-300)
    if isinstance(a, str) and isinstance(b, str) and a.lower() in ("inf", "") and b.lower() in (
            "inf", ""):
        return True
    return a == b


def jsonable(v):
    """JSON has no nan/inf: those become null, everything else stays exactly as read."""
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, dict):
        return {k: jsonable(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [jsonable(x) for x in v]
    if isinstance(v, np.generic):
        return jsonable(v.item())
    return v


def to_float(s):
    if s is None:
        return math.nan
    s = s.strip()
    if not s:
        return math.nan
    try:
        return float(s)
    except ValueError:
        return math.nan


def distinct(values):
    """Distinct values in a stable, readable order: numbers sorted (None = inviscid last)."""
    out = []
    for v in values:
        if not any(same_value(v, u) for u in out):
            out.append(v)
    if all(v is None or finite(v) for v in out):
        out.sort(key=lambda v: (v is None, v if v is not None else 0))
    return out


def group_by(runs, key):
    groups = []
    for r in runs:
        k = key(r)
        for g in groups:
            if all(same_value(a, b) for a, b in zip(g[0], k)):
                g[1].append(r)
                break
        else:
            groups.append((k, [r]))
    return groups
