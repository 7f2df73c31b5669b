"""ISA troposphere, eqs. (18)–(23) of the seed.

All functions take numpy arrays of any shape (and complex values, so that complex-step
derivatives go through). The public functions refuse altitudes outside 0–11 000 m, the range
of the troposphere model; the underscore versions used on the hot path do not check.
"""

from __future__ import annotations

import numpy as np

from flightdyn.core.checks import check_range
from flightdyn.core.constants import ALTITUDE_MAX, ALTITUDE_MIN, R_S
from flightdyn.model import equations as eq
from flightdyn.model.equations import DENSITY_EXPONENT  # noqa: F401  (re-exported)


def check_altitude(altitude, name: str = "altitude"):
    """Refuse altitudes outside the ISA troposphere model (0–11 000 m)."""
    return check_range(
        altitude,
        f"{name} (m)",
        low=ALTITUDE_MIN,
        high=ALTITUDE_MAX,
        hint="the model is the ISA troposphere, eqs. (18)-(23), valid from 0 to 11000 m",
    )


_temperature = eq.temperature
_density = eq.density
_speed_of_sound = eq.speed_of_sound


def temperature(altitude):
    """Static temperature T in K, eq. (18): T = T0 + T_h h.

    Parameters
    ----------
    altitude : array_like
        Pressure altitude h_G in m, 0–11 000.

    Examples
    --------
    >>> round(float(temperature(11000.0)), 9)
    216.65
    """
    return _temperature(check_altitude(altitude))


def density(altitude):
    """Air density ρ in kg/m³, eq. (21).

    Examples
    --------
    >>> float(density(0.0))
    1.225
    """
    return _density(check_altitude(altitude))


def pressure(altitude):
    """Static pressure p = ρ R_s T in Pa (ideal gas, consistent with eqs. (19)–(21))."""
    h = check_altitude(altitude)
    return _density(h) * R_S * _temperature(h)


def speed_of_sound(altitude):
    """Speed of sound a = √(κ R_s T) in m/s, eq. (23).

    Examples
    --------
    >>> round(float(speed_of_sound(0.0)), 3)
    340.292
    """
    return _speed_of_sound(check_altitude(altitude))


def mach_to_tas(mach, altitude):
    """True airspeed V_a in m/s for a Mach number at an altitude, eq. (23)."""
    return np.asarray(mach) * speed_of_sound(altitude)


def tas_to_mach(tas, altitude):
    """Mach number of a true airspeed V_a (m/s) at an altitude, eq. (23)."""
    return np.asarray(tas) / speed_of_sound(altitude)
