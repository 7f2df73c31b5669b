"""Flight-envelope maps over altitude x Mach at a given mass and centre of gravity (issue 5, item 6).

For one aircraft, k_m and m_s: the trim status regions (ok / thrust-limited / no-equilibrium),
the MIL-F-8785C levels of the short-period damping and of the phugoid (category B by default),
and the steepest coordinated level turn (limiting bank) of :mod:`flightdyn.turns.performance`.
Everything is computed on whole grids at once.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from flightdyn.qualities.handling import check_category
from flightdyn.model.aircraft import require_aircraft
from flightdyn.core.errors import InputError
from flightdyn.core.status import DEFAULT_CATEGORY, Status

DEFAULT_ALTITUDES = np.linspace(0.0, 11000.0, 45)
DEFAULT_MACHS = np.round(np.linspace(0.25, 0.9, 53), 4)
#: Integer code of each trim status in the maps' ``status_code`` (the order of the palette's
#: colours, :data:`flightdyn.core.palette.STATUS_COLOURS`, not the order of :class:`Status`).
STATUS_CODES: dict[Status, int] = {Status.OK: 0, Status.THRUST_LIMITED: 1, Status.IDLE_LIMITED: 2,
                                   Status.NO_EQUILIBRIUM: 3, Status.NOT_CONVERGED: 4}
MAX_POINTS = 250_000


def envelope_maps(aircraft, *, altitude=None, mach=None, static_margin: float = 0.2, mass_coeff: float = 0.5,
                  category: str = DEFAULT_CATEGORY, turn: bool = True, gamma: float = 0.0) -> xr.Dataset:
    """Status, handling levels and turn limits over altitude x Mach.

    Parameters
    ----------
    aircraft : str or Aircraft
    altitude, mach : sequence of float, optional
        Axes (m; Mach). Defaults: 0–11 000 m in 45 steps, Mach 0.25–0.9 in 53 steps.
    static_margin, mass_coeff : float
        m_s and k_m (defaults 0.2 and 0.5).
    category : {"A", "B", "C"}
        MIL-F-8785C flight-phase category of the levels.
    turn : bool
        Also compute the turn limits (max bank, what limits it).
    gamma : float
        Flight-path angle of the trims (rad; 0, level flight).

    Returns
    -------
    xarray.Dataset
        Dims (altitude, mach): ``status`` and ``status_code`` (:data:`STATUS_CODES`), the trim
        (``alpha``, ``dphr``, ``dth``, ``va``), the modes (``sp_wn``, ``sp_zeta``, ``ph_zeta``,
        ``ph_period``), the levels ``level_sp_damping``, ``level_sp_frequency``, ``level_phugoid``,
        ``level_overall`` (0 where not assessed) and ``cap``, ``inside_envelope`` (the real limits), ``real_max_mach`` (dim
        altitude: the real speed boundary, for the six airliners), and with ``turn`` ``max_bank``
        (rad, capped by the limit load factor), ``limited_by`` and ``model_max_bank``.

    Examples
    --------
    >>> ds = envelope_maps(get_aircraft("A320"), altitude=[3000.0, 10000.0], mach=[0.4, 0.8], turn=False)
    >>> ds.status.sel(altitude=10000.0, mach=0.4).item(), ds.status.sel(altitude=3000.0, mach=0.4).item()
    ('no-equilibrium', 'ok')
    """
    category = check_category(category)  # a plain "A", "B" or "C" for the files' attributes
    from flightdyn.analysis.grid import trim_grid
    from flightdyn.qualities.handling import handling_from_grid

    ac = require_aircraft(aircraft)
    alt = np.asarray(DEFAULT_ALTITUDES if altitude is None else altitude, dtype=float)
    m = np.asarray(DEFAULT_MACHS if mach is None else mach, dtype=float)
    if alt.ndim != 1 or m.ndim != 1 or alt.size * m.size > MAX_POINTS:
        raise InputError(f"envelope axes must be one-dimensional with at most {MAX_POINTS} points in all")
    if not isinstance(turn, bool):
        raise InputError(f"turn must be True or False, got {turn!r}")
    grid = trim_grid(ac, altitude=alt, mach=m, static_margin=[static_margin], mass_coeff=[mass_coeff], gamma=gamma)
    levels = handling_from_grid(grid, category=category, aircraft=[ac])
    flat = grid.isel(aircraft=0, static_margin=0, mass_coeff=0)

    def squeeze(x):
        return np.asarray(x).reshape(alt.size, m.size)

    dims = ("altitude", "mach")
    status = flat.status.values
    codes = np.vectorize(STATUS_CODES.get)(status).astype("i1")
    ds = xr.Dataset(
        {
            "status": (dims, status, {"long_name": "trim status"}),
            "status_code": (dims, codes, {"long_name": "trim status code",
                                          "flag_meanings": " ".join(f"{v}:{k}" for k, v in STATUS_CODES.items())}),
            **{name: (dims, flat[name].values, dict(flat[name].attrs))
               for name in ("alpha", "dphr", "dth", "va", "sp_wn", "sp_zeta", "ph_zeta", "ph_period")},
            "level_sp_damping": (dims, squeeze(levels.sp_damping), {"long_name": f"MIL-F-8785C level, short-period damping (cat. {category})"}),
            "level_sp_frequency": (dims, squeeze(levels.sp_frequency),
                                   {"long_name": f"MIL-F-8785C level, short-period frequency (CAP; cat. {category})"}),
            "cap": (dims, squeeze(levels.cap), {"units": "g-1 s-2", "long_name": "control anticipation parameter"}),
            "level_phugoid": (dims, squeeze(levels.phugoid), {"long_name": f"MIL-F-8785C level, phugoid (cat. {category})"}),
            "level_overall": (dims, squeeze(levels.overall), {"long_name": f"MIL-F-8785C overall level (cat. {category})"}),
        },
        coords={"altitude": ("altitude", alt, {"units": "m"}), "mach": ("mach", m, {"units": "1"})},
        attrs={"aircraft": ac.name, "static_margin": float(static_margin), "mass_coeff": float(mass_coeff),
               "category": category, "gamma": float(gamma)},
    )
    if turn:
        from flightdyn.turns.performance import turn_limits

        lim = turn_limits(ac, altitude=alt[:, None], mach=m[None, :], static_margin=static_margin, mass_coeff=mass_coeff)
        ds["max_bank"] = (dims, np.asarray(lim.max_bank, dtype=float), {"units": "rad", "long_name": "limiting bank angle"})
        ds["limited_by"] = (dims, np.asarray(lim.limited_by).astype(str), {"long_name": "what limits the bank"})
        ds["model_max_bank"] = (dims, np.asarray(lim.model_max_bank, dtype=float),
                                {"units": "rad", "long_name": "limiting bank of the seed's model alone (no load-factor limit)"})
    from flightdyn.model.limits import limits_known, max_operating_mach

    ds["inside_envelope"] = (dims, flat.inside_envelope.values.reshape(alt.size, m.size),
                             {"long_name": "inside the real envelope (M_MO, V_MO, ceiling: flightdyn.model.limits)"})
    if limits_known(ac):
        ds["real_max_mach"] = ("altitude", max_operating_mach(ac, alt),
                               {"units": "1", "long_name": "real envelope's speed boundary min(M_MO, Mach of V_MO)"})
    return ds
