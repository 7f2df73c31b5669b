"""The real limits of the six airliners, and whether a flight condition lies inside them.

The seed's model knows no operating limit: it trims wherever lift and thrust allow, up to the
top of the troposphere and at any load factor. The aircraft it names do not fly there. This
module holds the limits a real aircraft of each type is certified to (SPEC decisions 15, 17); an
aircraft carries its own (:attr:`Aircraft.limits <flightdyn.model.aircraft.Aircraft.limits>`, None
when unknown), so a user's file can give them:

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

import math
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
UNKNOWN_REASON = "limits unknown"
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

    A limit a user's file leaves out is NaN: it is never checked, and :meth:`record` gives null.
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
        >>> from flightdyn import get_aircraft
        >>> get_aircraft("A320").limits.record()["vmo_kt"]
        350.0
        """
        def known(value):
            return value if math.isfinite(value) else None

        return {"mmo": known(self.mmo), "vmo_kt": known(round(self.vmo_kt, 9)), "ceiling_m": known(self.ceiling),
                "mtow_kg": known(self.mtow), "oew_kg": known(self.oew), "load_factor_limit": known(self.load_factor_limit),
                "openap_type": self.openap_type, "openap_aircraft": self.openap_aircraft, "note": self.note,
                "source": dict(self.source)}

    def missing(self) -> list[str]:
        """File keys of the limits that are not known (NaN), in the order of :data:`LIMIT_FIELDS`."""
        return [key for key, (attr, *_rest) in LIMIT_FIELDS.items() if not math.isfinite(getattr(self, attr))]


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


#: Fields of a user's ``[aircraft.limits]`` table: file key -> (RealLimits attribute, factor to SI,
#: plausible range in the key's unit, meaning).
LIMIT_FIELDS: dict[str, tuple[str, float, tuple[float, float], str]] = {
    "mmo": ("mmo", 1.0, (0.1, 0.99), "maximum operating Mach number M_MO"),
    "vmo_kt": ("vmo", KNOT, (50.0, 500.0), "maximum operating speed V_MO, kt CAS"),
    "ceiling_m": ("ceiling", 1.0, (1000.0, 20000.0), "certified ceiling, m"),
    "mtow_kg": ("mtow", 1.0, (500.0, 700000.0), "certified maximum take-off mass, kg"),
    "oew_kg": ("oew", 1.0, (300.0, 400000.0), "operating empty mass, kg"),
    "load_factor_limit": ("load_factor_limit", 1.0, (1.5, 6.0), "positive limit manoeuvring load factor, clean"),
}


@lru_cache(maxsize=1)
def _table() -> dict[str, dict]:
    text = resources.files("flightdyn.model").joinpath("data/limits.toml").read_text(encoding="utf-8")
    return {row["name"]: row for row in tomllib.loads(text)["aircraft"]}


def builtin_reference(name: str) -> dict:
    """``limits``, ``openap_type`` and ``jsbsim_model`` of a built-in aircraft, from ``data/limits.toml``.

    Read once by :mod:`flightdyn.model.registry` when it builds the six aircraft; every other
    module takes the limits from :attr:`Aircraft.limits <flightdyn.model.aircraft.Aircraft.limits>`.
    """
    row = _table().get(name)
    if row is None:
        return {}
    where = f"OpenAP 2.6.2, openap/data/aircraft/{row['openap_file']}.yml ({row['openap_aircraft']}), limits"
    source = {"mmo": f"{where}.MMO", "vmo_kt": f"{where}.VMO (kt CAS)", "ceiling_m": f"{where}.ceiling",
              "mtow_kg": f"{where}.MTOW", "oew_kg": f"{where}.OEW", "load_factor_limit": LOAD_FACTOR_SOURCE}
    n_limit = float(cs25_limit_load_factor(row["mtow_kg"]))
    limits = RealLimits(aircraft=name, openap_type=row["openap_type"], openap_aircraft=row["openap_aircraft"],
                        mmo=float(row["mmo"]), vmo=float(row["vmo_kt"]) * KNOT, ceiling=float(row["ceiling_m"]),
                        mtow=float(row["mtow_kg"]), oew=float(row["oew_kg"]), load_factor_limit=n_limit,
                        source=source, note=row.get("note", ""))
    return {"limits": limits, "openap_type": row["openap_type"], "jsbsim_model": row.get("jsbsim_model", "")}


def limits_from_values(name: str, values: dict, sources: dict, *, openap_type: str = "") -> RealLimits:
    """The :class:`RealLimits` of a user's aircraft from the given values (SI; a missing one is NaN).

    Parameters
    ----------
    name : str
        The aircraft's name.
    values : dict
        RealLimits attribute -> value in SI (``mmo``, ``vmo`` m/s CAS, ``ceiling`` m, ``mtow``,
        ``oew`` kg, ``load_factor_limit``); those left out are unknown (NaN, never checked).
    sources : dict
        File key -> the source the file gives for it.
    openap_type : str, optional
        The OpenAP type code the file names.

    Examples
    --------
    >>> lim = limits_from_values("X1", {"mmo": 0.8}, {"mmo": "type certificate"})
    >>> lim.mmo, lim.missing()
    (0.8, ['vmo_kt', 'ceiling_m', 'mtow_kg', 'oew_kg', 'load_factor_limit'])
    """
    nan = float("nan")
    return RealLimits(aircraft=name, openap_type=openap_type, openap_aircraft="",
                      mmo=values.get("mmo", nan), vmo=values.get("vmo", nan), ceiling=values.get("ceiling", nan),
                      mtow=values.get("mtow", nan), oew=values.get("oew", nan),
                      load_factor_limit=values.get("load_factor_limit", nan), source=dict(sources))


def limits_known(aircraft) -> bool:
    """Whether real limits are known for ``aircraft`` (its :attr:`~flightdyn.model.aircraft.Aircraft.limits`).

    Examples
    --------
    >>> from flightdyn import get_aircraft
    >>> limits_known(get_aircraft("a-320"))
    True
    """
    return _aircraft_limits(aircraft) is not None


def _aircraft_limits(aircraft):
    from flightdyn.model.aircraft import require_aircraft

    return require_aircraft(aircraft).limits


def real_limits(aircraft) -> RealLimits:
    """The real limits of an aircraft (the six airliners have them; a user's file may give them).

    Parameters
    ----------
    aircraft : Aircraft

    Returns
    -------
    RealLimits

    Raises
    ------
    InputError
        For an aircraft without known limits (a user's file that gives none).

    References
    ----------
    OpenAP 2.6.2 aircraft data; CS-25.337(b); SPEC decisions 15 and 17.

    Examples
    --------
    >>> from flightdyn import get_aircraft
    >>> lim = real_limits(get_aircraft("A320"))
    >>> lim.mmo, round(lim.vmo_kt, 6), lim.ceiling, lim.load_factor_limit
    (0.82, 350.0, 12500.0, 2.5)
    """
    lim = _aircraft_limits(aircraft)
    if lim is None:
        raise InputError(f"no real limits are known for aircraft {aircraft.name!r}: give them in its file "
                         "([aircraft.limits], see flightdyn aircraft --template)")
    return lim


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
    ('above MMO, above VMO', 'limits unknown')
    """
    code = np.asarray(code, dtype=int)
    return np.where(code == UNKNOWN_CODE, UNKNOWN_REASON, _REASON_TABLE[np.where(code < 0, 0, code)])


def limit_arrays(aircraft) -> dict | None:
    """The keyword arguments of :func:`envelope_code` for ``aircraft`` (SI), or None if unknown.

    Examples
    --------
    >>> from flightdyn import get_aircraft
    >>> limit_arrays(get_aircraft("A320"))["mmo"]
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
    aircraft : Aircraft
        The aircraft (its :attr:`~flightdyn.model.aircraft.Aircraft.limits`).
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
    >>> from flightdyn import get_aircraft
    >>> a320 = get_aircraft("A320")
    >>> chk = inside_envelope(a320, [3000.0, 10000.0], 0.8)
    >>> chk.inside.tolist(), chk.reason.tolist()
    ([False, True], ['above VMO', ''])
    >>> inside_envelope(a320, 0.0, 0.54, load_factor=3.97).reason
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
    aircraft : Aircraft
    altitude : float or array_like
        m (0–11 000).

    Returns
    -------
    ndarray

    Examples
    --------
    >>> from flightdyn import get_aircraft
    >>> a320 = get_aircraft("A320")
    >>> round(float(max_operating_mach(a320, 3000.0)), 3), float(max_operating_mach(a320, 10000.0))
    (0.627, 0.82)
    """
    lim = real_limits(aircraft)
    return np.fmin(lim.mmo, mach_at_cas(lim.vmo, altitude))  # fmin: a limit the file leaves out (NaN) bounds nothing
