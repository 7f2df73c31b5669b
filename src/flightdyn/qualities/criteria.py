"""The MIL-F-8785C criteria for Class III airplanes as a data table, per flight-phase category.

The seed's Figure 3 is not reproduced in its text, so the criteria are those of MIL-F-8785C for
Class III (large, heavy) airplanes (SPEC decision 10), kept here so that they can be corrected
in one place; :mod:`flightdyn.qualities.handling` grades the modes against them.

References
----------
MIL-F-8785C (1980): §1.3, §1.8, §3.2.1.2, §3.2.2.1.1 and figures 1–3, §3.2.2.1.2.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from flightdyn.core.errors import InputError
from flightdyn.core.status import DEFAULT_CATEGORY

# Flight-phase categories of MIL-F-8785C §1.8 (A non-terminal, rapid manoeuvring or precise
# tracking; B non-terminal, gradual manoeuvres: climb, cruise, descent; C terminal: take-off,
# approach, landing): flightdyn.core.status.CATEGORIES, default B (SPEC decision 10).
#: Level value meaning "worse than Level 3".
WORSE_THAN_LEVEL_3 = 4
#: Level value meaning "not assessed" (point without an equilibrium).
NOT_ASSESSED = 0


class PhugoidLimit(NamedTuple):
    """One level of §3.2.1.2: ζ_p >= ``zeta_min`` and time to double >= ``t_double_min`` (s)."""

    zeta_min: float
    t_double_min: float


class DampingBand(NamedTuple):
    """One level of §3.2.2.1.2: ``low`` <= ζ_sp <= ``high``."""

    low: float
    high: float


class FrequencyBand(NamedTuple):
    """One level of §3.2.2.1.1: ``cap_low`` <= CAP <= ``cap_high`` (rad s⁻² g⁻¹), ω_sp >= ``wn_min`` (rad/s)."""

    cap_low: float
    cap_high: float
    wn_min: float


_INF = math.inf
#: The phugoid requirement of §3.2.1.2 is the same for every category.
_PHUGOID = (
    PhugoidLimit(zeta_min=0.04, t_double_min=0.0),  # Level 1
    PhugoidLimit(zeta_min=0.0, t_double_min=0.0),  # Level 2
    PhugoidLimit(zeta_min=-_INF, t_double_min=55.0),  # Level 3
)

#: The short-period damping bands of §3.2.2.1.2 are the same for categories A and C.
_SP_DAMPING_A_C = (DampingBand(0.35, 1.30), DampingBand(0.25, 2.00), DampingBand(0.15, _INF))

#: CAP bounds of §3.2.2.1.1 (figures 1–3) per category: the lower CAP bound and ω_sp minimum of
#: Level 1, then those of Level 2, rad s⁻² g⁻¹ and rad/s. The upper CAP bound is 3.6 at Level 1
#: and 10 at Level 2 in every category.
_SP_FREQUENCY_LOWS = {
    #    (CAP low, ω_sp min) Level 1, (CAP low, ω_sp min) Level 2
    "A": ((0.28, 1.0), (0.16, 0.6)),
    "B": ((0.085, 0.0), (0.038, 0.0)),
    "C": ((0.16, 0.7), (0.096, 0.4)),
}


def _sp_frequency_bands(level1, level2) -> tuple[FrequencyBand, FrequencyBand, FrequencyBand]:
    """Levels 1, 2, 3 of §3.2.2.1.1 from the (CAP low, ω_sp min) of Levels 1 and 2; Level 3 is
    this module's reading of the figures: the Level 2 lower bounds, no upper CAP bound."""
    return (FrequencyBand(level1[0], 3.6, level1[1]), FrequencyBand(level2[0], 10.0, level2[1]),
            FrequencyBand(level2[0], _INF, level2[1]))


#: MIL-F-8785C criteria for Class III airplanes, per flight-phase category, Levels 1, 2, 3 in
#: that order (SPEC decision 10). Level 3 of ``sp_frequency`` is this module's reading of the
#: figures (see the module docstring): the Level 2 lower bounds, no upper CAP bound.
MIL_F_8785C_CLASS_III: dict[str, dict[str, tuple]] = {
    category: {
        "phugoid": _PHUGOID,
        "sp_damping": damping,
        "sp_frequency": _sp_frequency_bands(*_SP_FREQUENCY_LOWS[category]),
    }
    for category, damping in (
        ("A", _SP_DAMPING_A_C),
        ("B", (DampingBand(0.30, 2.00), DampingBand(0.20, 2.00), DampingBand(0.15, _INF))),
        ("C", _SP_DAMPING_A_C),
    )
}

CRITERIA: tuple[str, ...] = ("phugoid", "sp_damping", "sp_frequency")


def check_category(category) -> str:
    """Return the flight-phase category as ``"A"``, ``"B"`` or ``"C"`` (case-insensitive).

    Parameters
    ----------
    category : str
        MIL-F-8785C flight-phase category.

    Returns
    -------
    str

    Raises
    ------
    InputError
        For anything else.

    Examples
    --------
    >>> check_category("b")
    'B'
    """
    if isinstance(category, str) and category.strip().upper() in MIL_F_8785C_CLASS_III:
        return category.strip().upper()
    raise InputError(f"category = {category!r} is not allowed: use 'A', 'B' or 'C' (MIL-F-8785C flight phases)")


def criteria(category: str = DEFAULT_CATEGORY) -> dict[str, tuple]:
    """The criteria of one category: ``{"phugoid": …, "sp_damping": …, "sp_frequency": …}``.

    Parameters
    ----------
    category : {"A", "B", "C"}, optional
        Flight-phase category; default B.

    Returns
    -------
    dict
        Each value is a tuple of three limits (Levels 1, 2, 3): :class:`PhugoidLimit`,
        :class:`DampingBand`, :class:`FrequencyBand`.

    References
    ----------
    MIL-F-8785C §3.2.1.2, §3.2.2.1.1, §3.2.2.1.2; SPEC decision 10.

    Examples
    --------
    >>> criteria("A")["sp_frequency"][0]
    FrequencyBand(cap_low=0.28, cap_high=3.6, wn_min=1.0)
    """
    return MIL_F_8785C_CLASS_III[check_category(category)]
