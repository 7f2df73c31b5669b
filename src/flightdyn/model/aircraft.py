"""Aircraft data (tables 1–3) and the derived coefficients of §7 for a configuration.

:class:`Aircraft` holds what the seed's tables give; :func:`configure` derives, for a static
margin m_s and a mass coefficient k_m, every coefficient the model needs, eqs. (8), (15),
(60)–(67), (77)–(80). Both are frozen: a new configuration is a new value. The fields of a
:class:`Configuration` may be numpy arrays of any (broadcastable) shape, which is how whole
grids of aircraft x m_s x k_m are evaluated at once.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np

from flightdyn.core import display
from flightdyn.core.checks import check_range
from flightdyn.core.constants import ALPHA0, C_LTQ, DEPSILON_DALPHA, INERTIA_FRACTION, TAIL_ARM_FRACTION

#: Numeric fields of an aircraft, in the order of the data file, with their units.
NUMERIC_FIELDS: dict[str, str] = {
    "max_thrust": "N",
    "aspect_ratio": "1",
    "tail_aspect_ratio": "1",
    "wing_area": "m2",
    "tail_area": "m2",
    "mean_chord": "m",
    "fuselage_length": "m",
    "mtow": "kg",
    "owe": "kg",
}


@dataclass(frozen=True, repr=False)
class Aircraft(display.Displayed):
    """One airliner as given by tables 1–3 of the seed (SI units).

    Attributes
    ----------
    name, full_name, team, engine : str
        Short name (``"A320"``), full name (``"Airbus A-320"``), team (Table 1), engine type.
    max_thrust : float
        F_0, total sea-level static thrust of all engines, N (Table 1, eq. (24)).
    aspect_ratio, tail_aspect_ratio : float
        λ and λ_t (Table 2).
    wing_area, tail_area : float
        S and S_t, m² (Table 2).
    mean_chord : float
        c̄, m (Table 2).
    fuselage_length : float
        L_fus, m (Table 2).
    mtow, owe : float
        Maximum take-off and operating empty masses, kg (Table 3).
    engine_count : int
        Number of engines (2 for the seed's six).
    source : str
        Where the numbers come from.
    limits : RealLimits or None
        The real operating limits (SPEC decisions 15, 17): the six airliners have OpenAP's and
        CS-25's; a user's file may give them (``[aircraft.limits]``); None when unknown.
    openap_type : str
        OpenAP type code (``"a320"``) for the drag and thrust comparison, or ``""``.
    jsbsim_model : str
        The JSBSim aircraft compared with it (``"A320"`` or ``"737"``), or ``""``.

    The aircraft flows down from the edge (command line, web, :func:`flightdyn.get_aircraft`):
    every function below takes this object and never looks a name up again.
    """

    name: str
    full_name: str
    team: str
    engine: str
    max_thrust: float
    aspect_ratio: float
    tail_aspect_ratio: float
    wing_area: float
    tail_area: float
    mean_chord: float
    fuselage_length: float
    mtow: float
    owe: float
    engine_count: int = 2
    source: str = ""
    limits: Any = field(default=None, hash=False, repr=False)
    openap_type: str = ""
    jsbsim_model: str = ""

    def numeric(self) -> dict[str, float]:
        """The numeric fields as a dict (the inputs of :func:`configure_parameters`)."""
        return {key: getattr(self, key) for key in NUMERIC_FIELDS}

    def _table(self) -> display.Table:
        return aircraft_table(self)


@dataclass(frozen=True, repr=False)
class Configuration(display.Displayed):
    """Derived model coefficients of one aircraft at (m_s, k_m); fields may be arrays.

    Every attribute is SI or dimensionless; the seed equation is given beside each.
    """

    static_margin: np.ndarray  # m_s (78)
    mass_coeff: np.ndarray  # k_m (8)
    mass: np.ndarray  # m, kg (8)
    inertia: np.ndarray  # I_yy, kg m² (15)
    max_thrust: np.ndarray  # F_0, N (24)
    wing_area: np.ndarray  # S, m²
    tail_area: np.ndarray  # S_t, m²
    mean_chord: np.ndarray  # c̄, m
    aspect_ratio: np.ndarray  # λ
    tail_aspect_ratio: np.ndarray  # λ_t
    tail_arm: np.ndarray  # l_t, m (67)
    tail_volume: np.ndarray  # V_t (79), times the optional scale
    cl_w_alpha: np.ndarray  # C_Lwα (61)
    cl_t_alpha: np.ndarray  # C_Ltα (62)
    cl0: np.ndarray  # C_L0 (60)
    cl_alpha: np.ndarray  # C_Lα (64)
    cl_dphr: np.ndarray  # C_Lδ (65)
    cl_q: np.ndarray  # C_Lq, m (66)
    cm_alpha: np.ndarray  # C_mα (77)
    cm_dphr: np.ndarray  # C_mδ (80)
    cm_q: np.ndarray  # C_mq (80)

    @property
    def area_ratio(self) -> np.ndarray:
        """S_t / S."""
        return self.tail_area / self.wing_area

    @property
    def shape(self) -> tuple[int, ...]:
        """Broadcast shape of all fields."""
        return np.broadcast_shapes(*(np.shape(getattr(self, f.name)) for f in fields(self)))

    def reshape(self, shape: tuple[int, ...]) -> "Configuration":
        """The same configuration with every field broadcast to ``shape``."""
        return Configuration(**{f.name: np.broadcast_to(getattr(self, f.name), shape) for f in fields(self)})

    def __getitem__(self, index) -> "Configuration":
        shape = self.shape
        return Configuration(**{f.name: np.broadcast_to(getattr(self, f.name), shape)[index] for f in fields(self)})

    def _table(self) -> display.Table:
        return display.configuration_table(self)


def require_aircraft(aircraft, what: str = "aircraft") -> Aircraft:
    """``aircraft`` itself if it is an :class:`Aircraft`; else a clear :class:`InputError`.

    Below the edge every function takes the object (SPEC decision 17): a name reaching here means
    a caller skipped :func:`flightdyn.get_aircraft`.

    Examples
    --------
    >>> require_aircraft("A320")
    Traceback (most recent call last):
    ...
    flightdyn.core.errors.InputError: aircraft must be an Aircraft (resolve a name or a file with flightdyn.get_aircraft first), got 'A320'
    """
    if isinstance(aircraft, Aircraft):
        return aircraft
    from flightdyn.core.errors import InputError

    shown = repr(aircraft) if len(repr(aircraft)) <= 60 else repr(aircraft)[:57] + "..."
    raise InputError(f"{what} must be an Aircraft (resolve a name or a file with flightdyn.get_aircraft first), "
                     f"got {shown}")


def lift_gradient(aspect_ratio):
    """Lift-curve slope of a lifting surface, eqs. (61)/(62): π λ / (1 + √(1 + (λ/2)²)), per rad.

    Examples
    --------
    >>> round(float(lift_gradient(9.39)), 6)
    5.085854
    """
    ar = np.asarray(aspect_ratio, dtype=float)
    return np.pi * ar / (1.0 + np.sqrt(1.0 + (ar / 2.0) ** 2))


def mass_from_coeff(mass_coeff, owe, mtow):
    """Mass m = (1 − k_m) OWE + k_m MTOW in kg, eq. (8)."""
    k = np.asarray(mass_coeff, dtype=float)
    return (1.0 - k) * owe + k * mtow


def check_mass_coeff(mass_coeff):
    """Refuse k_m outside [0.1, 1] (eq. (8))."""
    return check_range(
        mass_coeff, "mass coefficient k_m", low=0.1, high=1.0, hint="eq. (8) takes 0.1 <= k_m <= 1 (OWE + fuel to MTOW)"
    )


#: Static margins accepted, in mean chords (eq. (78)): the seed studies 0.2 and 1; below 0 the
#: aircraft is statically unstable, and beyond these bounds the centre of gravity leaves the aircraft.
STATIC_MARGIN_RANGE = (-1.0, 2.0)
#: Factors accepted on the tail volume V_t (session 1, Q4).
TAIL_VOLUME_SCALE_MAX = 10.0


def check_static_margin(static_margin):
    """Static margin m_s (eq. (78)) inside :data:`STATIC_MARGIN_RANGE`."""
    low, high = STATIC_MARGIN_RANGE
    return check_range(static_margin, "static margin m_s", low=low, high=high,
                       hint="m_s is in mean chords (the seed studies 0.2 and 1; negative is statically unstable)")


def configure_parameters(
    params: dict[str, np.ndarray], *, static_margin, mass_coeff, tail_volume_scale=1.0
) -> Configuration:
    """Derive the coefficients of §7 from numeric aircraft fields (arrays broadcast together).

    Parameters
    ----------
    params : dict
        The fields of :data:`NUMERIC_FIELDS`, floats or broadcastable arrays.
    static_margin, mass_coeff : array_like
        m_s (−1 to 2, :data:`STATIC_MARGIN_RANGE`) and k_m (0.1–1).
    tail_volume_scale : array_like, optional
        Factor applied to the tail volume V_t of eq. (79) where it enters C_mδ and C_mq, eq. (80)
        (session 1, Q4). Default 1: the seed's model.
    """
    ms = np.asarray(check_static_margin(static_margin), dtype=float)
    km = np.asarray(check_mass_coeff(mass_coeff), dtype=float)
    scale = np.asarray(check_range(tail_volume_scale, "tail volume scale", low=0.0, low_open=True,
                                   high=TAIL_VOLUME_SCALE_MAX), dtype=float)
    p = {k: np.asarray(v, dtype=float) for k, v in params.items()}
    s, st, c = p["wing_area"], p["tail_area"], p["mean_chord"]
    ratio = st / s
    clw = lift_gradient(p["aspect_ratio"])  # (61)
    clt = lift_gradient(p["tail_aspect_ratio"])  # (62)
    tail_arm = TAIL_ARM_FRACTION * p["fuselage_length"]  # (67)
    tail_volume = tail_arm * st / (c * s) * scale  # (79)
    mass = mass_from_coeff(km, p["owe"], p["mtow"])  # (8)
    return Configuration(
        static_margin=ms,
        mass_coeff=km,
        mass=mass,
        inertia=INERTIA_FRACTION * mass * p["fuselage_length"] ** 2 / 12.0,  # (15)
        max_thrust=p["max_thrust"],
        wing_area=s,
        tail_area=st,
        mean_chord=c,
        aspect_ratio=p["aspect_ratio"],
        tail_aspect_ratio=p["tail_aspect_ratio"],
        tail_arm=tail_arm,
        tail_volume=tail_volume,
        cl_w_alpha=clw,
        cl_t_alpha=clt,
        cl0=-(clw - clt * ratio * DEPSILON_DALPHA) * ALPHA0,  # (60)
        cl_alpha=clw + ratio * clt * (1.0 - DEPSILON_DALPHA),  # (64)
        cl_dphr=ratio * clt,  # (65)
        cl_q=tail_arm * ratio * clt * C_LTQ,  # (66)
        cm_alpha=-ms * clw,  # (77)
        cm_dphr=-tail_volume * clt,  # (80)
        cm_q=-tail_volume * clt * C_LTQ,  # (80)
    )


def configure(aircraft: Aircraft, *, static_margin, mass_coeff, tail_volume_scale=1.0) -> Configuration:
    """Coefficients of ``aircraft`` at static margin m_s and mass coefficient k_m.

    Parameters
    ----------
    aircraft : Aircraft
    static_margin : float or array_like
        m_s, eq. (78); positive is statically stable.
    mass_coeff : float or array_like
        k_m in [0.1, 1], eq. (8).
    tail_volume_scale : float, optional
        Multiplies V_t in C_mδ and C_mq, eq. (80). Default 1.

    Examples
    --------
    >>> from flightdyn import get_aircraft
    >>> cfg = configure(get_aircraft("A320"), static_margin=0.2, mass_coeff=0.5)
    >>> round(float(cfg.mass), 1)
    56616.5
    """
    return configure_parameters(
        aircraft.numeric(), static_margin=static_margin, mass_coeff=mass_coeff, tail_volume_scale=tail_volume_scale
    )


def aircraft_table(ac) -> display.Table:
    """The :class:`Table` of an :class:`~flightdyn.model.aircraft.Aircraft` (tables 1–3)."""
    rows = [("full name", ac.full_name, ""), ("team", ac.team, ""), ("engine", ac.engine, ""),
            ("engines", str(ac.engine_count), "")]
    rows += [(key, display.fmt(getattr(ac, key)), "" if unit == "1" else unit.replace("m2", "m²"))
             for key, unit in NUMERIC_FIELDS.items()]
    return display.Table(f"Aircraft — {ac.name}", (), tuple(rows),
                         summary=display.pick(rows, "full name", "max_thrust", "wing_area", "mtow"))
