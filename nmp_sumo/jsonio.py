"""JSON the project writes is valid JSON: a non-finite float (NaN, inf) is written as ``null``."""

from __future__ import annotations

import json
import math
from typing import Any


def finite_or_none(obj: Any) -> Any:
    """``obj`` with every NaN / inf float (Python or numpy) inside dicts, lists and tuples
    replaced by ``None``; other values unchanged."""
    if isinstance(obj, float):  # numpy.float64 is a float
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: finite_or_none(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [finite_or_none(v) for v in obj]
    if type(obj).__module__ == "numpy" and hasattr(obj, "dtype") and obj.dtype.kind == "f" \
            and getattr(obj, "ndim", 1) == 0:  # numpy.float32 and friends
        v = float(obj)
        return v if math.isfinite(v) else None
    return obj


def dumps(obj: Any, **kw) -> str:
    """``json.dumps`` of :func:`finite_or_none` ``(obj)`` with ``allow_nan=False``: never writes
    the ``NaN`` / ``Infinity`` tokens that strict JSON parsers reject."""
    return json.dumps(finite_or_none(obj), allow_nan=False, **kw)
