"""Parsing of quantities typed by a person, and conversions at the edges.

Inside flightdyn everything is SI (m, m/s, rad, s). This module is the only place that turns
text such as ``"26000ft"``, ``"FL260"``, ``"180kt"``, ``"M0.7"`` or ``"27deg"`` into SI floats;
it uses `pint` for the units themselves. A bare number takes the default unit of the
quantity (metres for altitudes, degrees for angles typed by a person: SPEC decision 13).
"""

from __future__ import annotations

import math
import re
import warnings
from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

from flightdyn.core.constants import FOOT
from flightdyn.core.errors import InputError

#: Longest text read as one quantity ("26000 ft", "92.6 m/s"): longer text is refused before pint parses it.
MAX_QUANTITY_CHARS = 40
_FLIGHT_LEVEL = re.compile(r"^\s*FL\s*(\d{1,3}(?:\.\d*)?)\s*$", re.IGNORECASE)
_MACH = re.compile(r"^\s*M(?:ach)?\s*([-+0-9.eE]+)\s*$", re.IGNORECASE)


@lru_cache(maxsize=1)
def _registry():
    import pint

    # Pilots write NM, nm or Nm for nautical miles (seed 001 writes "Nm"): here they never mean
    # nanometres or newton-metres.
    ureg = pint.UnitRegistry(on_redefinition="ignore")
    for alias in ("NM", "nm", "Nm"):
        ureg.define(f"{alias} = nautical_mile")
    ureg.define("kts = knot")
    return ureg


#: Bare numbers converted without pint (importing pint and building its registry costs about 0.5 s,
#: most of a cold ``flightdyn trim``): (default unit, target) -> conversion, each exactly pint's
#: (``tests/test_units.py`` checks it).
_BARE_CONVERSIONS = {("m", "m"): float, ("second", "second"): float, ("degree", "radian"): math.radians,
                     ("knot", "m/s"): lambda v: v * 0.5144444444444445, ("NM", "m"): lambda v: v * 1852.0,
                     ("degree/minute", "radian/second"): lambda v: v * 0.0002908882086657216}
#: The units people type most, converted without pint: (unit as typed, target) -> pint's factor, the
#: float pint multiplies by (so the value is pint's to the bit, ``tests/test_units.py``); any other
#: unit, or another spelling, goes to pint.
_COMMON_FACTORS = {
    **{(u, "m"): 1.0 for u in ("m", "meter", "meters", "metre", "metres")},
    **{(u, "m"): 0.30479999999999996 for u in ("ft", "feet", "foot")},
    **{(u, "m"): 1852.0 for u in ("NM", "nm", "Nm")},
    ("km", "m"): 1000.0,
    **{(u, "m/s"): 0.5144444444444445 for u in ("kt", "kts", "knot", "knots")},
    ("m/s", "m/s"): 1.0, ("km/h", "m/s"): 0.2777777777777778,
    **{(u, "radian"): 0.017453292519943295 for u in ("deg", "degree", "degrees")},
    **{(u, "radian"): 1.0 for u in ("rad", "radian", "radians")},
    ("deg/s", "radian/second"): 0.017453292519943295, ("deg/min", "radian/second"): 0.0002908882086657216,
    ("rad/s", "radian/second"): 1.0,
    **{(u, "second"): 1.0 for u in ("s", "sec", "second", "seconds")},
    **{(u, "second"): 60.0 for u in ("min", "minute", "minutes")},
    ("h", "second"): 3600.0,
}
_NUMBER_UNIT = re.compile(r"^([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*([A-Za-z/]+)$")


def _common_unit(raw: str, target: str) -> float | None:
    """``raw`` in ``target`` units if it is a number and a unit of :data:`_COMMON_FACTORS`, else None."""
    match = _NUMBER_UNIT.match(raw)
    factor = match and _COMMON_FACTORS.get((match.group(2), target))
    return None if factor is None else float(match.group(1)) * factor


def _quantity(text: str, what: str, default_unit: str, target: str, examples: str) -> float:
    """Parse ``text`` as a quantity convertible to ``target``; a bare number takes ``default_unit``."""
    raw = str(text).strip()
    if not raw:
        raise InputError(f"empty {what}: give a value such as {examples}")
    if len(raw) > MAX_QUANTITY_CHARS:
        raise InputError(f"{what} {raw[:20]!r}... has {len(raw)} characters: a value such as {examples} has at most "
                         f"{MAX_QUANTITY_CHARS}")
    if "**" in raw or "^" in raw:
        raise InputError(f"malformed {what} {raw!r}: powers are not allowed; expected a value such as {examples}")
    if ":" in raw or "," in raw:
        raise InputError(f"malformed {what} {raw!r}: expected one value such as {examples} (where a list is allowed, "
                         "give several values or a range START:STOP:STEP)")
    try:
        number = float(raw)
    except ValueError:
        number = None
    if number is not None and (default_unit, target) in _BARE_CONVERSIONS:
        si = _BARE_CONVERSIONS[default_unit, target](number)
    elif number is None and (common := _common_unit(raw, target)) is not None:
        si = common
    else:
        si = _with_pint(raw, number, what, default_unit, target, examples)
    if math.isnan(si):
        raise InputError(f"{what} {raw!r} is not a number: give a value such as {examples}")
    if not math.isfinite(si):
        raise InputError(f"{what} {raw!r} is too large: it is not a finite number in SI units")
    return si


def _with_pint(raw: str, number: float | None, what: str, default_unit: str, target: str, examples: str) -> float:
    """:func:`_quantity` by pint: ``raw`` (``number`` if it is a bare number) in ``target`` units."""
    import pint

    ureg = _registry()
    if number is not None:
        value = ureg.Quantity(number, default_unit)
    elif not re.match(r"^[-+]?(\d|\.\d)", raw):
        raise InputError(f"malformed {what} {raw!r}: expected a number with a unit such as {examples}")
    else:
        try:
            value = ureg.Quantity(raw)
        except Exception:  # noqa: BLE001 - pint's parser raises many kinds (ZeroDivisionError, AssertionError, ...)
            raise InputError(f"malformed {what} {raw!r}: expected a number with a unit such as {examples}") from None
        if isinstance(value, (int, float)):
            value = ureg.Quantity(float(value), default_unit)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # an overflow is refused below, by name
            return float(value.to(target).magnitude)
    except pint.errors.DimensionalityError:
        unit = f"{value.units:~}"
        if not unit:
            raise InputError(f"malformed {what} {raw!r}: expected one number with a unit such as {examples}") from None
        raise InputError(f"{what} {raw!r} has units of {unit}, not of {what}: use e.g. {examples}") from None
    except Exception:  # noqa: BLE001 - e.g. offset units or complex magnitudes
        raise InputError(f"malformed {what} {raw!r}: expected a number with a unit such as {examples}") from None


def parse_altitude(text: str | float) -> float:
    """Altitude in m from ``"8000"``, ``"8000m"``, ``"26000ft"`` or ``"FL260"`` (bare numbers are m).

    Examples
    --------
    >>> round(parse_altitude("FL260"), 3)
    7924.8
    >>> parse_altitude("8000")
    8000.0
    """
    match = _FLIGHT_LEVEL.match(str(text))
    if match:
        return float(match.group(1)) * 100.0 * FOOT
    return _quantity(text, "altitude", "m", "m", "8000, 8000m, 26000ft or FL260")


@dataclass(frozen=True)
class Speed:
    """A speed typed by a person: a Mach number or a true airspeed in m/s."""

    kind: Literal["mach", "tas"]
    value: float


def parse_speed(text: str | float) -> Speed:
    """Speed from ``"M0.7"`` (Mach), ``"180kt"``, ``"92.6m/s"`` or a bare number in kt.

    Examples
    --------
    >>> parse_speed("M0.7")
    Speed(kind='mach', value=0.7)
    >>> round(parse_speed("180kt").value, 4)
    92.6
    """
    match = _MACH.match(str(text))
    if match:
        return Speed("mach", parse_mach(match.group(1)))
    value = _quantity(text, "speed", "knot", "m/s", "180kt, 92.6m/s or M0.7")
    try:
        bare = float(str(text).strip())
    except ValueError:
        bare = None
    if bare is not None and 0 < bare < 2:
        raise InputError(f"speed {text!r} without a unit reads as {bare:g} kt: for a Mach number write M{bare:g}, "
                         "for a true airspeed give a unit (180kt, 92.6m/s)")
    return Speed("tas", value)


def parse_mach(text: str | float) -> float:
    """Mach number from ``"0.7"`` or ``"M0.7"``."""
    match = _MACH.match(str(text))
    raw = match.group(1) if match else str(text).strip()
    try:
        value = float(raw)
    except ValueError:
        raise InputError(f"malformed Mach number {text!r}: expected e.g. 0.7 or M0.7") from None
    if not math.isfinite(value):
        raise InputError(f"Mach number {text!r} is not a finite number")
    return value


def parse_angle(text: str | float) -> float:
    """Angle in rad from ``"27deg"``, ``"0.47rad"`` or a bare number in degrees.

    Examples
    --------
    >>> round(parse_angle("180deg"), 6)
    3.141593
    >>> round(parse_angle("0.5 rad"), 6)
    0.5
    """
    return _quantity(text, "angle", "degree", "radian", "27deg, 27 or 0.47rad")


def parse_length(text: str | float, *, default_unit: str = "NM") -> float:
    """Length in m from ``"0.9NM"``, ``"1500m"``, ``"5000ft"``; a bare number takes ``default_unit``."""
    return _quantity(text, "length", default_unit, "m", "0.9NM, 1500m or 5000ft")


def parse_rate(text: str | float, *, default_unit: str = "degree/minute") -> float:
    """Turn rate in rad/s from ``"180deg/min"``, ``"3deg/s"``; a bare number takes ``default_unit``."""
    return _quantity(text, "turn rate", default_unit, "radian/second", "180deg/min, 3deg/s or 180")


def parse_duration(text: str | float, *, default_unit: str = "second", what: str = "duration",
                   examples: str = "60, 60s or 1min") -> float:
    """Duration in s from ``"60s"``, ``"1min"``; a bare number takes ``default_unit``; ``what`` names it in messages."""
    return _quantity(text, what, default_unit, "second", examples)


def parse_float(text: str | float, what: str) -> float:
    """A plain finite float, with an error that names ``what``."""
    try:
        value = float(str(text).strip())
    except ValueError:
        raise InputError(f"malformed {what} {text!r}: expected a number") from None
    if not math.isfinite(value):
        raise InputError(f"{what} {text!r} is not a finite number")
    return value


#: Most values one START:STOP:STEP range or one list may expand to.
MAX_LIST_VALUES = 100_000


def range_count(start: float, stop: float, step: float) -> int:
    """Number of values of the range START:STOP:STEP, STOP included (to 1e-9 of a step).

    A range that is not increasing counts 1: :func:`parse_values` refuses it with its own message
    once the count is known to be small.

    Raises
    ------
    InputError
        If the range has no end (an infinite number of steps).

    Examples
    --------
    >>> range_count(0.4, 0.8, 0.1), range_count(0.0, 11000.0, 500.0), range_count(1.0, 0.0, 1.0)
    (5, 23, 1)
    """
    if not (step > 0 and stop >= start):
        return 1
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        span = (stop - start) / step
    if not math.isfinite(span):
        raise InputError(f"range {start:g}:{stop:g}:{step:g} has no end: give a finite START, STOP and STEP")
    return math.floor(span + 1e-9) + 1


def _split_range(text: str, what: str) -> list[str]:
    pieces = text.split(":")
    if len(pieces) != 3 or not all(p.strip() for p in pieces):
        raise InputError(f"{what} range {text!r}: a range is START:STOP:STEP (three values), e.g. 3000:10000:1000")
    return pieces


def count_values(parts, parse, what: str = "value", *, most: int | None = None) -> tuple[int, bool]:
    """(values that ``parts`` stand for, whether all were counted), without building any value.

    Parameters
    ----------
    parts : sequence of str
        Single values or START:STOP:STEP ranges.
    parse : callable
        Parses one value (the bounds of a range).
    what : str, optional
        The quantity, for messages.
    most : int, optional
        Stop counting as soon as the count passes it (the remaining parts are not parsed); the
        second item is then False.

    Returns
    -------
    tuple of (int, bool)

    Examples
    --------
    >>> count_values(["1", "0:10:2", "20"], float)
    (8, True)
    >>> count_values(["0:1e9:1"] * 3, float, most=10)
    (1000000001, False)
    """
    total = 0
    for text in parts:
        if most is not None and total > most:
            return total, False
        if ":" in text:
            start, stop, step = (parse(p) for p in _split_range(text, what))
            total += range_count(start, stop, step)
        else:
            total += 1
    return total, True


def parse_values(values, parse, what: str, *, unit: str = "", max_count: int = MAX_LIST_VALUES) -> list[float] | None:
    """Several values, or START:STOP:STEP ranges (STOP included), each part parsed with ``parse``.

    The number of values is counted from the ranges (:func:`count_values`) before any list is
    built, and refused beyond ``max_count``.

    Parameters
    ----------
    values : sequence of str or None
        As typed: ``["3000:10000:1000"]``, ``["0.4", "0.8"]``, ``["0.4,0.8"]``.
    parse : callable
        Parses one value (e.g. :func:`parse_altitude`), returns SI.
    what : str
        The quantity, for messages.
    unit : str, optional
        The SI unit of ``parse``'s result, for messages.
    max_count : int, optional
        Most values accepted in all.

    Returns
    -------
    list of float or None
        ``None`` when ``values`` is ``None``.

    Raises
    ------
    InputError
        For a malformed range (not three parts, STEP <= 0, STOP < START) or too many values.

    Examples
    --------
    >>> parse_values(["0.4:0.8:0.1"], float, "Mach number")
    [0.4, 0.5, 0.6, 0.7, 0.8]
    """
    if values is None:
        return None
    parts = [part.strip() for text in values for part in str(text).split(",") if part.strip()]
    total, complete = count_values(parts, parse, what, most=max_count)
    if total > max_count:
        raise InputError(f"{what}: {total}{'' if complete else ' or more'} values asked for; at most {max_count} "
                         "are allowed: use a larger STEP")
    out: list[float] = []
    u = f" {unit}" if unit else ""
    for text in parts:
        if ":" not in text:
            out.append(parse(text))
            continue
        start, stop, step = (parse(p) for p in _split_range(text, what))
        if not step > 0:
            raise InputError(f"{what} range {text!r}: STEP must be positive, got {step:g}{u}")
        if stop < start:
            raise InputError(f"{what} range {text!r}: STOP ({stop:g}{u}) is below START ({start:g}{u}); "
                             "write the smaller value first")
        # Rounded to 12 significant digits: 0.4:0.8:0.1 gives 0.7, not 0.7000000000000001.
        out += [float(f"{start + step * k:.12g}") for k in range(range_count(start, stop, step))]
    return out
