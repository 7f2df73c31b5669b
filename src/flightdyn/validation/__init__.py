"""How real is the course model? Its limits, aerodynamics, thrust and modes against real aircraft data.

:func:`validate` gathers, for one of the six airliners: the real limits (:mod:`flightdyn.model.limits`),
the comparison with OpenAP (:mod:`.openap_compare`), with JSBSim (:mod:`.jsbsim_compare`) and the
textbook approximations (:mod:`.approximations`), as one JSON-ready document — the one
``flightdyn validate --json`` prints.
"""

from __future__ import annotations

from flightdyn.model.registry import get_aircraft
from flightdyn.model.limits import real_limits


def validate(aircraft, *, static_margin: float = 0.2, mass_coeff: float = 0.5, jsbsim: bool = True,
             conditions=None, pulse: bool = True, jsbsim_fuel: str | None = None) -> dict:
    """Compare the seed's model of ``aircraft`` with its real limits, OpenAP and JSBSim.

    Parameters
    ----------
    aircraft, static_margin, mass_coeff
        As for :func:`~flightdyn.validation.openap_compare.compare_openap` (JSBSim's comparison
        uses JSBSim's mass, not ``mass_coeff``).
    jsbsim : bool, optional
        Include the JSBSim comparison (a few seconds).
    conditions : sequence of (altitude m, Mach), optional
        JSBSim conditions (default 6000 m and 10 000 m at M 0.7).
    pulse : bool, optional
        Also fit JSBSim's non-linear elevator-pulse response.
    jsbsim_fuel : {"file", "full"}, optional
        JSBSim's fuel: as its file gives it or full tanks (default: the 737 full, the A320 as its
        file gives, :data:`~flightdyn.validation.jsbsim_compare.DEFAULT_FUEL`).

    Returns
    -------
    dict
        ``aircraft``, ``limits``, ``grid`` (seed-grid points outside the real envelope, by
        reason), ``openap``, ``jsbsim`` (or None), ``approximations``.

    References
    ----------
    SPEC decision 15; issue 10.

    Examples
    --------
    >>> doc = validate("A320", jsbsim=False)
    >>> doc["limits"]["load_factor_limit"], doc["openap"]["type"]
    (2.5, 'a320')
    """
    import numpy as np

    from flightdyn.analysis.grid import trim_grid
    from flightdyn.model.limits import reason_text
    from flightdyn.validation.approximations import approximation_summary, approximation_table
    from flightdyn.validation.jsbsim_compare import DEFAULT_CONDITIONS, compare_jsbsim
    from flightdyn.validation.openap_compare import compare_openap

    ac = get_aircraft(aircraft)
    lim = real_limits(ac)
    ds = trim_grid(ac)
    codes = ds.envelope_code.values.ravel()
    reasons = {str(reason_text(c)): int(np.sum(codes == c)) for c in np.unique(codes) if c != 0}
    grid = {"points": int(codes.size), "outside": int(np.sum(codes != 0)), "by_reason": reasons}
    cmp = compare_openap(ac, static_margin=static_margin, mass_coeff=mass_coeff)
    approx = approximation_table(ac, static_margin=static_margin, mass_coeff=mass_coeff)
    inside = approx[approx["inside_envelope"]]
    doc = {
        "aircraft": ac.name,
        "limits": lim.record(),
        "grid": grid,
        "openap": cmp.record(),
        "jsbsim": (compare_jsbsim(ac, conditions=conditions or DEFAULT_CONDITIONS, static_margin=static_margin,
                                  pulse=pulse, fuel=jsbsim_fuel) if jsbsim else None),
        "approximations": {"static_margin": static_margin, "mass_coeff": mass_coeff,
                           "summary": approximation_summary(inside), "points": inside.to_dict("records")},
    }
    return doc


def headline(doc: dict) -> dict:
    """The ``validity`` block of ``summary.json``: the headline ratios of a :func:`validate` document.

    Parameters
    ----------
    doc : dict
        From :func:`validate`.

    Returns
    -------
    dict
        ``drag_ratio_median``, ``thrust_ratio_cruise_median``, ``thrust_ratio_climb_median``,
        ``ld_max`` ({``seed``, ``openap``, ``cl_seed``, ``cl_openap``}), ``grid_outside`` and
        ``grid_outside_by_reason``, ``limits`` and, with JSBSim, ``jsbsim_model`` and per
        condition the seed/JSBSim ratios of ω_sp and of the phugoid period (seed at m_s 0.2).
    """
    r = doc["openap"]["ratios"]
    out = {"drag_ratio_median": r["drag_ratio"]["median"], "drag_ratio_range": [r["drag_ratio"]["min"], r["drag_ratio"]["max"]],
           "thrust_ratio_cruise_median": r["thrust_ratio_cruise"]["median"],
           "thrust_ratio_climb_median": r["thrust_ratio_climb"]["median"], "ld_max": doc["openap"]["ld_max"],
           "openap_points": len(doc["openap"]["points"]), "grid_outside": doc["grid"]["outside"],
           "grid_points": doc["grid"]["points"], "grid_outside_by_reason": doc["grid"]["by_reason"],
           "limits": {k: doc["limits"][k] for k in ("mmo", "vmo_kt", "ceiling_m", "load_factor_limit")}}
    js = doc.get("jsbsim")
    if js:
        out["jsbsim_model"] = js["model"]
        out["jsbsim"] = [{"altitude_m": p["altitude_m"], "mach": p["mach"], "static_margin": p["static_margin"],
                          "sp_wn_ratio": _ratio(p["seed"].get("sp_wn_radps"), p["jsbsim"]["sp_wn_radps"]),
                          "ph_period_ratio": _ratio(p["seed"].get("ph_period_s"), p["jsbsim"]["ph_period_s"])}
                         for p in js["points"]]
    return out


def _ratio(a, b):
    return None if a is None or b is None or b == 0 else float(a) / float(b)


__all__ = ["validate", "headline"]
