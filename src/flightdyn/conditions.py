"""One flight condition typed by a person, read the same way by the command line and the explorer.

A flight condition is an aircraft, an altitude, a Mach number or a true airspeed, a static
margin m_s (eq. 78), a mass coefficient k_m (eq. 8) and a flight-path angle γ. The command line
(``flightdyn trim``, ``modes``, ``turn --aircraft``, ``sweep``) and the web API (``/api/trim`` …,
``/api/turn_limits``, ``/api/envelope``) parse each field with the parsers of :data:`PARSERS`
and turn the values into the keyword arguments of :func:`flightdyn.analysis.trim.trim` (and of
:func:`flightdyn.turns.performance.turn_limits`) with :func:`condition_kwargs`; each front end
only names the fields in its own words (``--mass-coeff`` or ``mass_coeff``).

>>> from flightdyn.core.units import parse_speed
>>> condition_kwargs(altitude=8000.0, static_margin=0.2, mass_coeff=0.5, speed=parse_speed("250kt"), gamma=0.0)
{'altitude': 8000.0, 'va': 128.61111111111111, 'static_margin': 0.2, 'mass_coeff': 0.5, 'gamma': 0.0}
"""

from __future__ import annotations

from collections.abc import Callable

from flightdyn.analysis.trim import check_gamma
from flightdyn.core.checks import check_range
from flightdyn.core.errors import InputError
from flightdyn.core.units import Speed, parse_altitude, parse_angle, parse_float, parse_mach, parse_speed
from flightdyn.model.atmosphere import mach_to_tas


def parse_static_margin(text: str | float) -> float:
    """A static margin m_s (eq. 78) typed by a person: a plain number.

    Examples
    --------
    >>> parse_static_margin(" 0.2 ")
    0.2
    """
    return parse_float(text, "static margin")


def parse_mass_coeff(text: str | float) -> float:
    """A mass coefficient k_m (eq. 8) typed by a person: a plain number.

    Its range [0.1, 1] is checked where the mass is made
    (:func:`flightdyn.model.aircraft.check_mass_coeff`), so that a list of them is refused whole.

    >>> parse_mass_coeff("1")
    1.0
    >>> parse_mass_coeff("half")
    Traceback (most recent call last):
    ...
    flightdyn.core.errors.InputError: malformed mass coefficient 'half': expected a number
    """
    return parse_float(text, "mass coefficient")


def parse_gamma(text: str | float) -> float:
    """A flight-path angle γ typed by a person (deg unless a unit is given), in rad.

    Checked by :func:`flightdyn.analysis.trim.check_gamma` (``|γ| <= GAMMA_LIMIT_DEG``), the one
    home of the limit.

    Examples
    --------
    >>> round(parse_gamma("3"), 6)
    0.05236
    >>> parse_gamma("60deg")
    Traceback (most recent call last):
    ...
    flightdyn.core.errors.InputError: flight-path angle gamma (deg) = 60 is outside the allowed range [-45, 45]: a steady climb or descent has |gamma| <= 45 deg
    """
    return float(check_gamma(parse_angle(text)))


#: The parser of each field of a flight condition, by its public name (the CLI flag with underscores).
PARSERS: dict[str, Callable[[str], object]] = {
    "altitude": parse_altitude,
    "mach": parse_mach,
    "speed": parse_speed,
    "static_margin": parse_static_margin,
    "mass_coeff": parse_mass_coeff,
    "gamma": parse_gamma,
}


def speed_kwargs(*, mach: float | None = None, speed: Speed | None = None) -> dict:
    """``{"mach": M}`` or ``{"va": V}`` (true airspeed, m/s) from a Mach number or a parsed speed.

    Parameters
    ----------
    mach : float, optional
        Mach number.
    speed : flightdyn.core.units.Speed, optional
        A speed typed as a Mach number (``M0.7``) or a true airspeed (m/s); used when ``mach`` is None.

    Raises
    ------
    InputError
        When neither or both are given (each front end first says so in its own words).

    Examples
    --------
    >>> speed_kwargs(mach=0.7)
    {'mach': 0.7}
    >>> speed_kwargs(speed=Speed("mach", 0.78))
    {'mach': 0.78}
    """
    if (mach is None) == (speed is None):
        raise InputError("give exactly one of mach (0.7) or speed (250kt, M0.7)")
    if mach is not None:
        return {"mach": mach}
    return {"mach" if speed.kind == "mach" else "va": speed.value}


def true_airspeed(speed: Speed, altitude: float | None, *, what: str = "speed",
                  altitude_name: str | None = "altitude") -> float:
    """True airspeed V_a (m/s) of a parsed speed: a Mach number is converted at ``altitude`` (ISA).

    Parameters
    ----------
    speed : flightdyn.core.units.Speed
        A true airspeed (m/s) or a Mach number, 0 < M < 1.
    altitude : float or None
        Altitude, m; a Mach number needs one.
    what : str, optional
        The value's name in the messages (``--speed``, ``speed``, ``--speeds value``).
    altitude_name : str or None, optional
        The name that gives an altitude (``--altitude``, ``altitude``), suggested when it is
        missing; None where none can be given.

    Raises
    ------
    InputError
        For a Mach number without an altitude, or outside (0, 1).

    Examples
    --------
    >>> true_airspeed(Speed("tas", 92.6), None)
    92.6
    >>> round(true_airspeed(Speed("mach", 0.5), 0.0), 2)
    170.15
    >>> true_airspeed(Speed("mach", 0.7), None, what="--speed", altitude_name="--altitude")
    Traceback (most recent call last):
    ...
    flightdyn.core.errors.InputError: --speed M0.7 is a Mach number: give a true airspeed (e.g. 180kt) or add --altitude to convert it with the ISA atmosphere
    """
    if speed.kind == "tas":
        return speed.value
    if altitude is None:
        hint = f" or add {altitude_name} to convert it with the ISA atmosphere" if altitude_name else ""
        raise InputError(f"{what} M{speed.value:g} is a Mach number: give a true airspeed (e.g. 180kt){hint}")
    check_range(speed.value, "Mach number", low=0.0, high=1.0, low_open=True, high_open=True)
    return float(mach_to_tas(speed.value, altitude))


def condition_kwargs(*, altitude: float, static_margin: float, mass_coeff: float, mach: float | None = None,
                     speed: Speed | None = None, gamma: float | None = None) -> dict:
    """Keyword arguments of :func:`flightdyn.analysis.trim.trim` from the parsed fields of a condition.

    Parameters
    ----------
    altitude : float
        Altitude, m.
    static_margin, mass_coeff : float
        m_s (eq. 78) and k_m (eq. 8).
    mach : float, optional
        Mach number; or ``speed``.
    speed : flightdyn.core.units.Speed, optional
        A Mach number or a true airspeed (m/s), instead of ``mach`` (:func:`speed_kwargs`).
    gamma : float, optional
        Flight-path angle, rad; left out when None (:func:`flightdyn.turns.performance.turn_limits`
        takes none).

    Examples
    --------
    >>> condition_kwargs(altitude=7924.8, static_margin=0.2, mass_coeff=0.5, mach=0.7)
    {'altitude': 7924.8, 'mach': 0.7, 'static_margin': 0.2, 'mass_coeff': 0.5}
    """
    kwargs = {"altitude": altitude, **speed_kwargs(mach=mach, speed=speed),
              "static_margin": static_margin, "mass_coeff": mass_coeff}
    if gamma is not None:
        kwargs["gamma"] = gamma
    return kwargs


__all__ = ["PARSERS", "condition_kwargs", "parse_gamma", "parse_mass_coeff", "parse_static_margin", "speed_kwargs",
           "true_airspeed"]
