"""Boundary checks shared by the public functions: finite values inside a stated range."""

from __future__ import annotations

import numpy as np

from flightdyn.core.errors import InputError


def _fmt(value) -> str:
    return f"{float(np.real(value)):.6g}"


def check_range(
    value,
    name: str,
    *,
    low: float | None = None,
    high: float | None = None,
    low_open: bool = False,
    high_open: bool = False,
    hint: str = "",
) -> np.ndarray:
    """Return ``value`` as a float array after checking it is finite and inside [low, high].

    Raises
    ------
    InputError
        Naming the first offending value and the allowed range.
    """
    arr = np.asarray(value)
    if arr.dtype.kind not in "fciub":
        raise InputError(f"{name} must be a number, got {value!r}")
    real = np.real(arr).astype(float)
    if real.size and _inside(real.min(), real.max(), low, high, low_open, high_open):
        return arr  # the common case in two reductions (NaN fails every comparison: the checks below name it)
    bad = ~np.isfinite(real)
    if np.any(bad):
        raise InputError(f"{name} must be a finite number, got {_fmt(real[bad].flat[0])}")
    for bound, out in ((low, None if low is None else real <= low if low_open else real < low),
                       (high, None if high is None else real >= high if high_open else real > high)):
        if bound is not None and np.any(out):
            first = float(real[out].flat[0])
            raise InputError(_message(name, first, low, high, low_open, high_open, hint), code="range", value=first,
                             low=low, high=high)
    return arr


def _inside(smallest, largest, low, high, low_open, high_open) -> bool:
    """Whether [smallest, largest] is finite and inside the range (False for NaN)."""
    if not (np.isfinite(smallest) and np.isfinite(largest)):
        return False
    above_low = low is None or (smallest > low if low_open else smallest >= low)
    below_high = high is None or (largest < high if high_open else largest <= high)
    return bool(above_low and below_high)


def _message(name, value, low, high, low_open, high_open, hint) -> str:
    left = "(" if low_open else "["
    right = ")" if high_open else "]"
    lo = "-inf" if low is None else f"{low:g}"
    hi = "inf" if high is None else f"{high:g}"
    text = f"{name} = {_fmt(value)} is outside the allowed range {left}{lo}, {hi}{right}"
    return f"{text}: {hint}" if hint else text
