"""The real limits of the six airliners, and whether a flight condition lies inside them.

The seed's model knows no operating limit: it trims wherever lift and thrust allow, up to the
top of the troposphere and at any load factor. The aircraft it names do not fly there. This
module holds the limits a real aircraft of each type is certified to (SPEC decision 15):

- M_MO, V_MO (calibrated airspeed), ceiling, MTOW and OEW from OpenAP's aircraft data
  (``model/data/limits.toml``, each value with its source; checked against
  ``openap.prop.aircraft`` by the tests);
- the positive limit manoeuvring load factor of CS-25.337(b), flaps up:
  n = 2.1 + 24 000 / (W + 10 000), W in lb, not less than 2.5 and not more than 3.8 — that is
  2.5 for every airliner (W > 50 000 lb).

:func:`inside_envelope` flags every point of any shape at once, with the reason when it is
outside: ``above MMO``, ``above VMO``, ``above ceiling``, ``above MTOW``,
``above load factor limit`` (several reasons are joined by ``", "``).
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources

import numpy as np

from flightdyn.core.constants import KAPPA, KNOT, R_S, RHO0, T0
from flightdyn.core.errors import InputError

#: Pounds per kilogram (exact: 1 lb = 0.45359237 kg).
LB_PER_KG = 1.0 / 0.45359237
#: CS-25.337(b) bounds on the positive limit manoeuvring load factor.
CS25_LOAD_FACTOR_MIN = 2.5
CS25_LOAD_FACTOR_MAX = 3.8
#: The limit load factor of every airliner here (clean configuration), CS-25.337(b).
LIMIT_LOAD_FACTOR = 2.5
LOAD_FACTOR_SOURCE = ("CS-25.337(b): n = 2.1 + 24000/(W + 10000), W in lb, at least 2.5 and at most 3.8 "
                      "(flaps up); 2.5 for every airliner")
#: Reasons a point is outside the real envelope, in the order of their bits.
REASONS = ("above MMO", "above VMO", "above ceiling", "above MTOW", "above load factor limit")
#: Reason given for an aircraft without known real limits (a user's file).
UNKNOWN_REASON = "no real limits known"
#: Code of a point whose aircraft has no known limits.
UNKNOWN_CODE = -1
#: Longest reason text (all five joined), for fixed-width string arrays.
REASON_DTYPE = "<U80"
_REASON_TABLE = np.array([", ".join(r for k, r in enumerate(REASONS) if code >> k & 1) for code in range(2 ** len(REASONS))],
                         dtype=REASON_DTYPE)


@dataclass(frozen=True)
class RealLimits:
    """Certified limits of one aircraft type.

    Attributes
    ----------
    aircraft : str
        flightdyn name (``"A320"``).
    openap_type : str
        OpenAP type code asked for (``"a320"``; ``"b733"`` for the B737-300).
    openap_aircraft : str
        The OpenAP aircraft whose data are used (``"Boeing 737-400"`` for ``b733``).
    mmo : float
        Maximum operating Mach number M_MO.
    vmo : float
        Maximum operating calibrated airspeed V_MO, m/s.
    ceiling : float
        Certified ceiling, m.
    mtow, oew : float
        Maximum take-off and operating empty masses, kg.
    load_factor_limit : float
        Positive limit load factor (CS-25.337, clean), at MTOW.
    source : dict
        The source of each value, by key.
    note : str
        A remark (the synonym used for the B737-300), or ``""``.
    """

    aircraft: str
    openap_type: str
    openap_aircraft: str
    mmo: float
    vmo: float
    ceiling: float
    mtow: float
    oew: float
    load_factor_limit: float
    source: dict = field(repr=False)
    note: str = ""

    @property
    def vmo_kt(self) -> float:
        """V_MO in kt CAS."""
        return self.vmo / KNOT

    def record(self) -> dict:
        """The limits as the ``limits`` block of ``flightdyn validate --json``.

        Returns
        -------
        dict
            ``mmo``, ``vmo_kt``, ``ceiling_m``, ``mtow_kg``, ``oew_kg``, ``load_factor_limit``,
            ``openap_type``, ``openap_aircraft``, ``note`` and ``source`` (one entry per value).

        Examples
        --------
        >>> real_limits("A320").record()["vmo_kt"]
        350.0
        """
        return {"mmo": self.mmo, "vmo_kt": round(self.vmo_kt, 9), "ceiling_m": self.ceiling, "mtow_kg": self.mtow,
                "oew_kg": self.oew, "load_factor_limit": self.load_factor_limit, "openap_type": self.openap_type,
                "openap_aircraft": self.openap_aircraft, "note": self.note, "source": dict(self.source)}


def cs25_limit_load_factor(mass):
    """Positive limit manoeuvring load factor of CS-25.337(b), flaps up.

    Parameters
    ----------
    mass : float or array_like
        Design mass, kg.

    Returns
    -------
    float or ndarray
        n = 2.1 + 24 000 / (W + 10 000) with W in lb, clipped to [2.5, 3.8].

    References
    ----------
    EASA CS-25 Amendment 27, CS 25.337(b).

    Examples
    --------
    >>> float(cs25_limit_load_factor(78000.0))
    2.5
    >>> round(float(cs25_limit_load_factor(10000.0)), 4)   # a light aircraft: 2.1 + 24000/32046
    2.8489
    """
    w_lb = np.asarray(mass, dtype=float) * LB_PER_KG
    return np.clip(2.1 + 24000.0 / (w_lb + 10000.0), CS25_LOAD_FACTOR_MIN, CS25_LOAD_FACTOR_MAX)


def calibrated_airspeed(mach, altitude):
    """Calibrated airspeed of a Mach number at a pressure altitude (subsonic), m/s.

    The impact pressure q_c = p [(1 + (κ−1)/2 M²)^(κ/(κ−1)) − 1] gives
    V_c = a0 √(2/(κ−1) [(q_c/p0 + 1)^((κ−1)/κ) − 1]), with the seed's ISA (18)–(23).

    Parameters
    ----------
    mach : float or array_like
        Mach number (< 1).
    altitude : float or array_like
        Pressure altitude, m (0–11 000).

    Returns
    -------
    ndarray
        V_c, m/s (equal to the true airspeed at sea level).

    References
    ----------
    Seed 000 eqs. (18)–(23) (ISA); St-Venant's compressible pitot relation.

    Examples
    --------
    >>> from flightdyn.model.atmosphere import speed_of_sound
    >>> round(float(calibrated_airspeed(0.5, 0.0) / speed_of_sound(0.0)), 12)
    0.5
    """
    from flightdyn.model.atmosphere import pressure

    m = np.asarray(mach, dtype=float)
    p = pressure(altitude)
    p0 = RHO0 * R_S * T0
    a0 = np.sqrt(KAPPA * R_S * T0)
    e = (KAPPA - 1.0) / KAPPA
    qc = p * ((1.0 + 0.5 * (KAPPA - 1.0) * m * m) ** (1.0 / e) - 1.0)
    return a0 * np.sqrt(2.0 / (KAPPA - 1.0) * ((qc / p0 + 1.0) ** e - 1.0))


@lru_cache(maxsize=1)
def _table() -> dict[str, dict]:
    text = resources.files("flightdyn.model").joinpath("data/limits.toml").read_text(encoding="utf-8")
    return {row["name"]: row for row in tomllib.loads(text)["aircraft"]}


def _name(aircraft) -> str:
    if hasattr(aircraft, "name"):
        return aircraft.name
    from flightdyn.model.registry import get_aircraft

    return get_aircraft(aircraft).name


def limits_known(aircraft) -> bool:
    """Whether real limits are known for ``aircraft`` (an Aircraft or any name of one).

    Examples
    --------
    >>> limits_known("a-320")
    True
    """
    try:
        return _name(aircraft) in _table()
    except InputError:
        return False


def real_limits(aircraft) -> RealLimits:
    """The real limits of one of the six airliners.

    Parameters
    ----------
    aircraft : Aircraft or str
        One of the six (any spelling :func:`~flightdyn.get_aircraft` accepts).

    Returns
    -------
    RealLimits

    Raises
    ------
    InputError
        For an aircraft without known limits (a user's file).

    References
    ----------
    OpenAP 2.6.2 aircraft data; CS-25.337(b); SPEC decision 15.

    Examples
    --------
    >>> lim = real_limits("A320")
    >>> lim.mmo, round(lim.vmo_kt, 6), lim.ceiling, lim.load_factor_limit
    (0.82, 350.0, 12500.0, 2.5)
    """
    name = _name(aircraft)
    if name not in _table():
        raise InputError(f"no real limits are known for aircraft {name!r}: they exist for {', '.join(_table())}")
    row = _table()[name]
    where = f"OpenAP 2.6.2, openap/data/aircraft/{row['openap_file']}.yml ({row['openap_aircraft']}), limits"
    source = {"mmo": f"{where}.MMO", "vmo_kt": f"{where}.VMO (kt CAS)", "ceiling_m": f"{where}.ceiling",
              "mtow_kg": f"{where}.MTOW", "oew_kg": f"{where}.OEW", "load_factor_limit": LOAD_FACTOR_SOURCE}
    n_limit = float(cs25_limit_load_factor(row["mtow_kg"]))
    return RealLimits(aircraft=name, openap_type=row["openap_type"], openap_aircraft=row["openap_aircraft"],
                      mmo=float(row["mmo"]), vmo=float(row["vmo_kt"]) * KNOT, ceiling=float(row["ceiling_m"]),
                      mtow=float(row["mtow_kg"]), oew=float(row["oew_kg"]), load_factor_limit=n_limit,
                      source=source, note=row.get("note", ""))


def envelope_code(altitude, mach, *, mass, load_factor, mmo, vmo, ceiling, mtow, load_factor_limit):
    """Bit code of the reasons a point is outside the real envelope (0: inside), batched.

    Bit k set means the k-th reason of :data:`REASONS`. Every argument broadcasts (SI: m, m/s CAS, kg).

    Examples
    --------
    >>> int(envelope_code(3000.0, 0.8, mass=60e3, load_factor=1.0, mmo=0.82, vmo=180.0, ceiling=12500.0,
    ...                   mtow=78e3, load_factor_limit=2.5))
    2
    """
    h = np.asarray(altitude, dtype=float)
    m = np.asarray(mach, dtype=float)
    tol = 1e-9
    flags = (m > np.asarray(mmo) * (1 + tol),
             calibrated_airspeed(m, h) > np.asarray(vmo) * (1 + tol),
             h > np.asarray(ceiling) * (1 + tol),
             np.asarray(mass, dtype=float) > np.asarray(mtow) * (1 + tol),
             np.asarray(load_factor, dtype=float) > np.asarray(load_factor_limit) * (1 + tol))
    code = np.zeros(np.broadcast_shapes(*(np.shape(f) for f in flags)), dtype=np.int8)
    for k, flag in enumerate(flags):
        code = code | (np.asarray(flag, dtype=np.int8) << k)
    return code


def reason_text(code):
    """The reasons of an :func:`envelope_code` as text (``""`` where inside), batched.

    Examples
    --------
    >>> str(reason_text(3)), str(reason_text(-1))
    ('above MMO, above VMO', 'no real limits known')
    """
    code = np.asarray(code, dtype=int)
    return np.where(code == UNKNOWN_CODE, UNKNOWN_REASON, _REASON_TABLE[np.where(code < 0, 0, code)])


def limit_arrays(aircraft) -> dict | None:
    """The keyword arguments of :func:`envelope_code` for ``aircraft`` (SI), or None if unknown.

    Examples
    --------
    >>> limit_arrays("A320")["mmo"]
    0.82
    """
    if not limits_known(aircraft):
        return None
    lim = real_limits(aircraft)
    return {"mmo": lim.mmo, "vmo": lim.vmo, "ceiling": lim.ceiling, "mtow": lim.mtow,
            "load_factor_limit": lim.load_factor_limit}


@dataclass(frozen=True)
class EnvelopeCheck:
    """Whether points lie inside the real envelope, and why not.

    Attributes
    ----------
    inside : bool or ndarray of bool
        True inside every real limit. False outside — and for an aircraft without known limits
        (``reason`` then says so: it is not known to be inside).
    reason : str or ndarray of str
        ``""`` inside; else the reasons, joined by ``", "``.
    """

    inside: object
    reason: object


def inside_envelope(aircraft, altitude, mach, *, mass=None, load_factor=1.0) -> EnvelopeCheck:
    """Flag flight conditions inside or outside the aircraft's real envelope, batched.

    Parameters
    ----------
    aircraft : Aircraft or str
        The aircraft.
    altitude : float or array_like
        Pressure altitude, m.
    mach : float or array_like
        Mach number.
    mass : float or array_like, optional
        kg (not checked against MTOW when omitted).
    load_factor : float or array_like, optional
        n (1 in level flight).

    Returns
    -------
    EnvelopeCheck
        Of the broadcast shape (scalars for scalar inputs).

    References
    ----------
    SPEC decision 15; OpenAP aircraft data; CS-25.337.

    Examples
    --------
    >>> chk = inside_envelope("A320", [3000.0, 10000.0], 0.8)
    >>> chk.inside.tolist(), chk.reason.tolist()
    ([False, True], ['above VMO', ''])
    >>> inside_envelope("A320", 0.0, 0.54, load_factor=3.97).reason
    'above VMO, above load factor limit'
    """
    shape = np.broadcast_shapes(np.shape(altitude), np.shape(mach), np.shape(mass) if mass is not None else (),
                                np.shape(load_factor))
    found = limit_arrays(aircraft)
    if found is None:
        code = np.full(shape, UNKNOWN_CODE, dtype=np.int8)
    else:
        code = np.broadcast_to(envelope_code(altitude, mach, mass=0.0 if mass is None else mass,
                                             load_factor=load_factor, **found), shape)
    inside, reason = code == 0, reason_text(code)
    if shape == ():
        return EnvelopeCheck(bool(inside), str(reason))
    return EnvelopeCheck(inside, reason)


def mach_at_cas(cas, altitude):
    """Mach number of a calibrated airspeed at a pressure altitude (inverse of :func:`calibrated_airspeed`).

    Parameters
    ----------
    cas : float or array_like
        Calibrated airspeed, m/s.
    altitude : float or array_like
        Pressure altitude, m (0–11 000).

    Returns
    -------
    ndarray

    Examples
    --------
    >>> round(float(mach_at_cas(calibrated_airspeed(0.7, 8000.0), 8000.0)), 12)
    0.7
    """
    from flightdyn.model.atmosphere import pressure

    p = pressure(altitude)
    p0 = RHO0 * R_S * T0
    a0 = np.sqrt(KAPPA * R_S * T0)
    e = (KAPPA - 1.0) / KAPPA
    vc = np.asarray(cas, dtype=float)
    qc = p0 * ((1.0 + 0.5 * (KAPPA - 1.0) * (vc / a0) ** 2) ** (1.0 / e) - 1.0)
    return np.sqrt(2.0 / (KAPPA - 1.0) * ((qc / p + 1.0) ** e - 1.0))


def max_operating_mach(aircraft, altitude):
    """The real envelope's speed boundary as a Mach number: min(M_MO, Mach of V_MO), batched.

    Parameters
    ----------
    aircraft : Aircraft or str
    altitude : float or array_like
        m (0–11 000).

    Returns
    -------
    ndarray

    Examples
    --------
    >>> round(float(max_operating_mach("A320", 3000.0)), 3), float(max_operating_mach("A320", 10000.0))
    (0.627, 0.82)
    """
    lim = real_limits(aircraft)
    return np.minimum(lim.mmo, mach_at_cas(lim.vmo, altitude))
