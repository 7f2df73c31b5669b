"""Values made JSON-ready: NaN and infinities become null, numpy types plain Python, complex [re, im].

>>> import numpy as np
>>> to_jsonable_tree({"a": np.float64(1.5), "b": [np.nan, 2j], "c": np.arange(2)})
{'a': 1.5, 'b': [None, [0.0, 2.0]], 'c': [0, 1]}
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np


def finite_or_none(value):
    """``float(value)``, or ``None`` for ``None``, NaN and infinities (JSON has no NaN)."""
    if value is None:
        return None
    v = float(value)
    return v if math.isfinite(v) else None


def to_jsonable_tree(value):
    """numpy scalars/arrays, complex numbers ([re, im]) and NaN (null) made JSON-ready, recursively."""
    if isinstance(value, Mapping):  # a dict, or the typed numbers of a study
        return {str(k): to_jsonable_tree(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [to_jsonable_tree(v) for v in value]
    if isinstance(value, np.ndarray):
        return to_jsonable_tree(value.tolist())
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, (complex, np.complexfloating)):
        return [finite_or_none(value.real), finite_or_none(value.imag)]
    if isinstance(value, (float, np.floating)):
        return finite_or_none(value)
    return value
