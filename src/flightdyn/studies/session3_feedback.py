"""Session 3, Q5 as an expert does it: handling on both linear models (SPEC decision 14), the
feedback at a point that fails Level 1, and its robustness over the grid (one gain, then a gain
schedule), with the stabiliser's travel and rate limits in the non-linear check."""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from flightdyn.qualities.handling import check_category
from flightdyn.core.status import DEFAULT_CATEGORY, Status
from flightdyn.model.aircraft import require_aircraft
from flightdyn.qualities.control_design import design_phr_feedback
from flightdyn.qualities.feedback_batch import design_phr_feedback_batch
from flightdyn.analysis.linear import linearize
from flightdyn.qualities.phr_limits import A320_ELEVATOR_LIMITS, A320_THS_LIMITS, A320_THS_RATE_ONLY, PhrLimits
from flightdyn.simulation.limited import simulate_phr_limited
from flightdyn.qualities.robustness import closed_loop_eigenvalues, gain_schedule, grid_levels, level_counts
from flightdyn.simulation.trajectory import wind_shear, wind_shear_deviation
from flightdyn.analysis.trim import trim
from flightdyn.studies.base import Study
from flightdyn.studies.results import FailingPointNumbers, RobustnessNumbers
from flightdyn.studies.prose import counted, in_languages, numbers_listed, texts, words
from flightdyn.plotting.session3 import failing_point_chart, robustness_chart

W_H = 2.0  # m/s, SPEC decision 7
#: The failing point of issue 13: ζ_sp ≈ 0.185 on the A320, worse than Level 1 in category B.
FAILING_POINT = {"altitude": 10000.0, "mach": 0.6, "static_margin": 1.0, "mass_coeff": 1.0}
#: Phugoid damping aimed at by the designs of this module (as the demonstration of session 3).
PH_ZETA_MIN = 0.5
#: Nodes of the gain schedule (a subset of the seed grid: the other grid points use interpolated gains).
SCHEDULE_ALTITUDES = (3000.0, 6000.0, 8000.0, 10000.0)
SCHEDULE_MACHS = (0.4, 0.6, 0.8)
LEVEL_NAMES = ("level_1", "level_2", "level_3", "worse")




def _poles_listed(loc, poles) -> str:
    """``-0.0123 +0.0456j, …``: complex poles written by ``loc``."""
    return loc.join(f"{loc.format(e.real, '.4f')} {loc.format(e.imag, '+.4f')}j" for e in poles)

def describe_limits(limits) -> dict[str, str]:
    """The PHR's limits in one line per language: travel and rate in degrees, servo, source."""
    lo, hi, rate = np.rad2deg(limits.travel_min), np.rad2deg(limits.travel_max), np.rad2deg(limits.rate_max)
    return texts("session3_feedback.limits.travel" if np.isfinite(lo) else "session3_feedback.limits.travel_free",
                 lo=lo, hi=hi, rate=rate, tau=limits.servo_time_constant, source=limits.source)

def both_models(ds, aircraft, *, category: str = DEFAULT_CATEGORY, ph_zeta_min: float = PH_ZETA_MIN) -> dict:
    """Open-loop levels on A4 and on the 5-state model, and a per-point design wherever either fails.

    The design at the failing points is :func:`~flightdyn.qualities.feedback_batch.design_phr_feedback_batch`
    (pole placement on A4, phugoid damping at least ``ph_zeta_min``, every point at once); its gain is then flown on
    both models (A5 − b5 [0, K]). ``ds`` is ``aircraft``'s grid.
    """
    ac = require_aircraft(aircraft)
    one = ds.squeeze("aircraft") if "aircraft" in ds.dims else ds
    ok = one.status.values == Status.OK
    l4, l5 = (grid_levels(one, model="a4", category=category, aircraft=ac),
              grid_levels(one, model="a5", category=category, aircraft=ac))
    fail = ok & ((np.asarray(l4.overall) > 1) | (np.asarray(l5.overall) > 1))
    gains = np.full(ok.shape + (4,), np.nan)
    where = np.nonzero(fail)
    rate_check = {"flown": 0, "rate_saturated": 0, "median_time_at_rate_limit_s": 0.0,
                  "rate_limit_deg_s": float(np.rad2deg(A320_THS_RATE_ONLY.rate_max))}
    if where[0].size:  # every failing point trimmed and designed at once, then flown with the stabiliser's rate
        points = {d: one[d].values[i] for d, i in zip(one.status.dims, where)}
        failing = trim(ac, **points)
        gains[where] = design_phr_feedback_batch(failing, category=category, ph_zeta_min=ph_zeta_min).K
        designed = np.isfinite(gains[where]).all(axis=-1)
        if designed.all():
            rate_check = stabiliser_rate_check(failing, gains[where])
    c4, c5 = (grid_levels(one, model="a4", gains=gains, category=category, aircraft=ac),
              grid_levels(one, model="a5", gains=gains, category=category, aircraft=ac))
    crit = {m: {name: level_counts(lv, ok, name) for name in ("overall", "phugoid", "sp_damping", "sp_frequency")}
            for m, lv in (("a4", l4), ("a5", l5))}
    closed = {m: level_counts(lv, fail) for m, lv in (("a4", c4), ("a5", c5))}
    return {"ok": ok, "levels_a4": l4, "levels_a5": l5, "fail": fail, "gains": gains, "closed_a4": c4, "closed_a5": c5,
            "criteria": crit, "closed_counts": closed, "dims": one.status.dims, "grid": one, "rate_check": rate_check}


#: The same servo with neither travel nor rate limit: the ideal law, flown by the same integrator.
UNLIMITED = PhrLimits(travel_min=-np.inf, travel_max=np.inf, rate_max=np.inf,
                      servo_time_constant=A320_THS_LIMITS.servo_time_constant, source="no limit")


def _theta_peak_deg(run, tr) -> float:
    return float(np.rad2deg(np.max(np.abs(run.states[:, 0, 4] - tr.state[4]))))


def elevator_loop(tr, lin, design, deviation, category: str) -> dict:
    """The PHR design's poles placed through the elevator instead (the C_mel δ_el term of eq. (75), δ_el = 0 in
    the seed; the PHR held at its trim), flown on the non-linear model with the A320 elevator's travel: the
    actuator a real aircraft closes its short-period loop with."""
    from flightdyn.analysis.linear import elevator_column
    from flightdyn.model.dynamics import IDX4
    from flightdyn.qualities.feedback_batch import design_feedback
    from flightdyn.qualities.pole_targets import CAP_MARGIN, SP_ZETA, WN_MARGIN, check_rule_options

    b_el = elevator_column(tr.state, tr.control, tr.configuration)[list(IDX4)]
    options = check_rule_options(category, SP_ZETA, PH_ZETA_MIN, CAP_MARGIN, WN_MARGIN)
    d = design_feedback(lin.A4, b_el, n_alpha=design.n_alpha, va=float(tr.va), category=category, options=options,
                        poles=design.target_poles)
    run = simulate_phr_limited(tr, feedback=d.K, initial_deviation=deviation, duration=240.0,
                               limits=A320_ELEVATOR_LIMITS, surface="elevator")
    return {"K": d.K, "designed": bool(d.designed), "travel_saturated": bool(run.travel_saturated[0]),
            "peak_rate_deg_s": float(np.rad2deg(run.peak_rate[0])),
            "peak_deflection_deg": float(np.rad2deg(np.max(np.abs(run.dphr[:, 0])))),
            "theta_peak_deg": _theta_peak_deg(run, tr), "left_domain": bool(run.left_domain[0]),
            "run": run}


def stabiliser_rate_check(trims, gains) -> dict:
    """The PHR laws ``gains`` (n, 4) flown at ``trims`` (a batch of n) through the wind shear for 120 s, the
    stabiliser moved at most at the A320's rate (its travel lifted, so that trims the seed's PHR carries beyond
    it are flown too): how many runs reach the rate limit, and for how long at the median run."""
    run = simulate_phr_limited(trims, feedback=gains, initial_deviation=wind_shear_deviation(trims, w_h=W_H),
                               duration=120.0, limits=A320_THS_RATE_ONLY, store_every=400)
    flown = ~run.left_domain
    return {"flown": int(flown.sum()), "rate_saturated": int((run.rate_saturated & flown).sum()),
            "median_time_at_rate_limit_s": float(np.median(run.time_at_rate_limit[flown])) if flown.any() else 0.0,
            "rate_limit_deg_s": float(np.rad2deg(A320_THS_RATE_ONLY.rate_max))}


def point_levels(tr, lin, k, category: str = DEFAULT_CATEGORY) -> dict:
    """Overall levels at one trim, open and closed loop with gain ``k``, on A4 and on the 5-state model."""
    ds = xr.Dataset({"A": (("row", "col"), lin.A), "B": (("row", "input"), lin.B), "status": ((), tr.status),
                     "va": ((), tr.va), "mass": ((), float(tr.configuration.mass)), "altitude": ((), float(tr.state[1]))},
                    coords={"aircraft": tr.aircraft.name})
    ac = tr.aircraft
    return {m: {"open": int(np.asarray(grid_levels(ds, model=m, category=category, aircraft=ac).overall)),
                "closed": int(np.asarray(grid_levels(ds, model=m, gains=k, category=category, aircraft=ac).overall))}
            for m in ("a4", "a5")}


def _limited_series(run, k=0):
    s = run.states[:, k]
    return run.time, {"V_a": s[:, 2], "alpha": s[:, 3], "theta": s[:, 4], "dphr": run.dphr[:, k]}


def damping_band(zeta: float, category: str):
    """The level of a short-period damping ``zeta`` by §3.2.2.1.2 alone, and its band in words
    (``0.15 ≤ ζ_sp < 0.20``: Level 3 of category B, between its lower bound and Level 2's)."""
    from flightdyn.qualities.criteria import MIL_F_8785C_CLASS_III

    bands = MIL_F_8785C_CLASS_III[category]["sp_damping"]
    level = next((k for k, band in enumerate(bands, 1) if band.low <= zeta <= band.high), len(bands) + 1)
    if level == 1:
        return level, texts("session3_feedback.q5_failing_point.band_inside", low=bands[0].low, high=bands[0].high)
    if level > len(bands):
        return level, texts("session3_feedback.q5_failing_point.band_worse", above=bands[-1].low)
    if zeta > bands[level - 2].high:  # over-damped: above the better level's upper bound
        return level, texts("session3_feedback.q5_failing_point.band_above", high=bands[level - 2].high)
    return level, texts("session3_feedback.q5_failing_point.band_below", low=bands[level - 1].low,
                        above=bands[level - 2].low)


def q5_failing_point(aircraft, *, point: dict | None = None, category: str = DEFAULT_CATEGORY) -> Study:
    """The PHR feedback where it is needed: a point that fails Level 1 open loop (issue 13, item 17)."""
    category = check_category(category)  # a plain "A", "B" or "C" for the files' attributes
    ac = require_aircraft(aircraft)
    point = dict(point or FAILING_POINT)
    tr = trim(ac, **point)
    lin = linearize(tr)
    design = design_phr_feedback(tr, category=category, ph_zeta_min=PH_ZETA_MIN)
    k = design.K
    lvl = point_levels(tr, lin, k, category)
    a4, b4 = lin.A4, lin.B4[:, :1]
    a5, b5 = lin.A5, lin.B5[:, :1]
    e4 = np.sort_complex(closed_loop_eigenvalues(a4, b4, k, "a4"))
    e5 = np.sort_complex(closed_loop_eigenvalues(a5, b5, k, "a5"))
    dev = wind_shear_deviation(tr, w_h=W_H)
    open_nl = wind_shear(tr, w_h=W_H, duration=240.0, dt=0.1)
    closed_nl = wind_shear(tr, w_h=W_H, duration=240.0, dt=0.1, feedback=k)
    outside = not (A320_THS_LIMITS.travel_min <= tr.dphr <= A320_THS_LIMITS.travel_max)
    limits = A320_THS_RATE_ONLY if outside else A320_THS_LIMITS
    limited = simulate_phr_limited(tr, feedback=k, initial_deviation=dev, duration=240.0, limits=limits)
    ideal = simulate_phr_limited(tr, feedback=k, initial_deviation=dev, duration=240.0, limits=UNLIMITED)
    elevator = elevator_loop(tr, lin, design, dev, category)
    sp_open = design.levels_before
    decay = {}
    for name, run in (("open", open_nl), ("closed", closed_nl)):
        d = np.abs(run["theta"].values - tr.state[4])
        decay[name] = float(d[-1] / d.max())
    d = np.abs(limited.states[:, 0, 4] - tr.state[4])
    decay["limited"] = float(d[-1] / d.max())
    summary = {"feedback_failing_point": {
        "altitude_m": point["altitude"], "mach": point["mach"], "static_margin": point["static_margin"],
        "mass_coeff": point["mass_coeff"], "K": [float(v) for v in k],
        "closed_loop_eigenvalues": [[float(e.real), float(e.imag)] for e in design.closed_loop_eigenvalues],
        "open_loop_level": lvl["a5"]["open"], "closed_loop_level": lvl["a5"]["closed"]}}
    numbers = {"point": point, "K": k, "sp_zeta_open": float(sp_open.sp_zeta), "levels": lvl,
               "closed_loop_a4": e4, "closed_loop_a5": e5, "decay_theta": decay,
               "trim_dphr_deg": float(np.rad2deg(tr.dphr)), "trim_outside_travel": bool(outside),
               "rate_saturated": bool(limited.rate_saturated[0]), "time_at_rate_limit_s": float(limited.time_at_rate_limit[0]),
               "dphr_peak_deg": float(np.rad2deg(np.max(np.abs(closed_nl["dphr"].values - tr.dphr)))),
               "theta_peak_limited_deg": _theta_peak_deg(limited, tr), "theta_peak_ideal_deg": _theta_peak_deg(ideal, tr),
               "elevator": {k_: v for k_, v in elevator.items() if k_ != "run"}, "summary": summary}
    kstr = in_languages(numbers_listed, tuple(map(float, k)), ".4g")
    p = point
    poles4 = in_languages(_poles_listed, tuple(complex(e) for e in e4 if e.imag >= 0))
    rate_deg = np.rad2deg(A320_THS_LIMITS.rate_max)
    travel = texts("session3_feedback.q5_failing_point.outside_travel" if outside else
                   "session3_feedback.q5_failing_point.inside_travel", rate_deg=rate_deg)
    d_level, d_band = damping_band(float(sp_open.sp_zeta), category)
    finding = texts("session3_feedback.q5_failing_point.finding", altitude=p["altitude"], mach=p["mach"],
                    damping_level=d_level, damping_band=d_band, category=category,
                    static_margin=p["static_margin"], mass_coeff=p["mass_coeff"], sp_zeta=float(sp_open.sp_zeta),
                    a4_open=lvl["a4"]["open"], a5_open=lvl["a5"]["open"], a4_closed=lvl["a4"]["closed"],
                    a5_closed=lvl["a5"]["closed"], gains=kstr, poles=poles4, open_pct=100 * decay["open"],
                    closed_pct=100 * decay["closed"], dphr_peak_deg=numbers["dphr_peak_deg"],
                    trim_dphr_deg=numbers["trim_dphr_deg"], travel=travel,
                    rate_limited_s=limited.time_at_rate_limit[0], limited_pct=100 * decay["limited"],
                    theta_limited_deg=numbers["theta_peak_limited_deg"], theta_ideal_deg=numbers["theta_peak_ideal_deg"],
                    elevator_gains=in_languages(numbers_listed, tuple(map(float, elevator["K"])), ".4g"),
                    el_rate_deg=elevator["peak_rate_deg_s"], el_deflection_deg=elevator["peak_deflection_deg"],
                    el_theta_deg=elevator["theta_peak_deg"], el_lo=np.rad2deg(A320_ELEVATOR_LIMITS.travel_min),
                    el_hi=np.rad2deg(A320_ELEVATOR_LIMITS.travel_max))
    table = pd.DataFrame({
        "model": ["A4", "A5 (h_G)"],
        "open-loop level": [lvl["a4"]["open"], lvl["a5"]["open"]],
        "closed-loop level": [lvl["a4"]["closed"], lvl["a5"]["closed"]],
        "closed-loop eigenvalues": ["; ".join(f"{e.real:.4f} {e.imag:+.4f}j" for e in e) for e in (e4, e5)],
    })
    data = xr.concat([open_nl.data, closed_nl.data], dim=xr.DataArray(["open loop", "closed loop"], dims="model"))

    data = data.assign({f"limited_{name}": ("time_limited", values, {"long_name": f"{name}, PHR travel and rate limited"})
                        for name, values in _limited_series(limited)[1].items()})
    data = data.assign({f"elevator_{name}": ("time_limited", values, {"long_name": f"{name}, loop through the elevator"})
                        for name, values in _limited_series(elevator["run"])[1].items()})
    data = data.assign_coords(time_limited=("time_limited", limited.time, {"units": "s"}))
    numbers["rate_limit_deg_s"] = float(rate_deg)
    return Study("s3q5c", words("phr_feedback_at_a_point_that_fails"),
                 data, FailingPointNumbers(**numbers), finding, failing_point_chart, table, subject=ac.full_name)


def q6_robustness(aircraft, *, point: dict, category: str = DEFAULT_CATEGORY) -> Study:
    """One gain flown over the whole grid, then a gain schedule over altitude and Mach (issue 13, item 18)."""
    category = check_category(category)  # a plain "A", "B" or "C" for the files' attributes
    from flightdyn.analysis.grid import trim_grid

    ac = require_aircraft(aircraft)
    ds = trim_grid(ac, include_matrices=True).squeeze("aircraft", drop=True)
    ds = ds.assign_coords(aircraft=ac.name)
    ok = ds.status.values == Status.OK
    k_single = design_phr_feedback(trim(ac, **point), category=category, ph_zeta_min=PH_ZETA_MIN).K
    sched = gain_schedule(ac, altitudes=SCHEDULE_ALTITUDES, machs=SCHEDULE_MACHS, static_margin=point["static_margin"],
                          mass_coeff=point["mass_coeff"], category=category, ph_zeta_min=PH_ZETA_MIN)
    dims = ds.status.dims
    h = ds.altitude.broadcast_like(ds.status).transpose(*dims).values
    m = ds.mach.broadcast_like(ds.status).transpose(*dims).values
    k_sched = sched.gains(h, m)
    cases = {"single": np.broadcast_to(k_single, ok.shape + (4,)), "schedule": k_sched}
    levels = {c: {mdl: grid_levels(ds, model=mdl, gains=g, category=category, aircraft=ac) for mdl in ("a4", "a5")}
              for c, g in cases.items()}
    both_l1 = {c: ok & (np.asarray(v["a4"].overall) == 1) & (np.asarray(v["a5"].overall) == 1) for c, v in levels.items()}
    counts = {c: {mdl: level_counts(lv, ok) for mdl, lv in v.items()} for c, v in levels.items()}
    # Non-linear check with the stabiliser's limits: every ok point, both gain sets, one batch.
    from flightdyn.simulation.trims import concat_trims

    flat = trim(ac, altitude=h[ok], mach=m[ok], static_margin=ds.static_margin.broadcast_like(ds.status)
                .transpose(*dims).values[ok], mass_coeff=ds.mass_coeff.broadcast_like(ds.status).transpose(*dims).values[ok])
    paired = concat_trims(flat, flat)
    gains = np.concatenate([cases["single"][ok], cases["schedule"][ok]])
    run = simulate_phr_limited(paired, feedback=gains, initial_deviation=wind_shear_deviation(paired, w_h=W_H),
                               duration=120.0, limits=A320_THS_LIMITS, store_every=400)
    n_ok = int(ok.sum())
    sat = {}
    for j, c in enumerate(cases):
        s = slice(j * n_ok, (j + 1) * n_ok)
        flown = ~run.trim_outside_travel[s]
        sat[c] = {"trim_outside_travel": int(run.trim_outside_travel[s].sum()), "flown": int(flown.sum()),
                  "travel_saturated": int(run.travel_saturated[s].sum()), "rate_saturated": int(run.rate_saturated[s].sum()),
                  "left_domain": int(run.left_domain[s].sum()),
                  "settled": int((flown & ~run.left_domain[s] & (run.final_ratio[s] < 0.2)).sum()),
                  "largest_remaining": float(np.nanmax(run.final_ratio[s])) if flown.any() else float("nan"),
                  "median_time_at_rate_limit_s": float(np.median(run.time_at_rate_limit[s][flown])) if flown.any() else 0.0,
                  "max_time_at_rate_limit_s": float(np.max(run.time_at_rate_limit[s][flown])) if flown.any() else 0.0}
    summary = {"robustness": {"single_gain_level_1_points": int(both_l1["single"].sum()),
                              "scheduled_gain_level_1_points": int(both_l1["schedule"].sum()), "points": n_ok}}
    numbers = {"point": point, "K_single": k_single, "schedule_nodes": {"altitude_m": list(SCHEDULE_ALTITUDES),
               "mach": list(SCHEDULE_MACHS)}, "schedule_filled_nodes": int(sched.filled.sum()), "counts": counts,
               "level_1_both": {c: int(v.sum()) for c, v in both_l1.items()}, "saturation": sat,
               "limits": describe_limits(A320_THS_LIMITS)["en"], "summary": summary}
    data = xr.Dataset({f"level_{c}_{mdl}": (dims, np.asarray(lv.overall)) for c, v in levels.items() for mdl, lv in v.items()},
                      coords={d: ds[d].values for d in dims})
    data["scheduled_K"] = (dims + ("gain",), k_sched)
    outside = np.zeros(ok.shape, dtype=bool)
    outside[ok] = run.trim_outside_travel[:n_ok]
    data["trim_outside_phr_travel"] = (dims, outside)
    data["status"] = (dims, ds.status.values, {"long_name": "trim status"})
    s1, s2 = sat["single"], sat["schedule"]
    ks = in_languages(numbers_listed, tuple(map(float, k_single)), ".4g")
    lim = describe_limits(A320_THS_LIMITS)
    level_counts_said = {f"{c}_{mdl}": texts("session3_feedback.counts", **counts[c][mdl]) for c in cases for mdl in ("a4", "a5")}
    shares = {"one_remaining_pct": 100 * s1["largest_remaining"], "sched_remaining_pct": 100 * s2["largest_remaining"]}
    finding = texts("session3_feedback.q6_robustness.finding", gains=ks, altitude=point["altitude"], mach=point["mach"],
                    static_margin=point["static_margin"], mass_coeff=point["mass_coeff"], n_ok=n_ok, **level_counts_said,
                    single_level_1=both_l1["single"].sum(), schedule_level_1=both_l1["schedule"].sum(),
                    node_altitudes=in_languages(numbers_listed, tuple(map(float, SCHEDULE_ALTITUDES)), ".0f"),
                    node_machs=in_languages(numbers_listed, tuple(map(float, SCHEDULE_MACHS)), "g"),
                    filled=counted("feedback.filled_nodes", int(sched.filled.sum())),
                    limits=lim,
                    **{f"one_{k}": v for k, v in s1.items()}, **{f"sched_{k}": v for k, v in s2.items()}, **shares)
    rows = []
    for c in cases:
        for mdl in ("a4", "a5"):
            rows.append({"gain": c, "model": mdl.upper(), **counts[c][mdl]})
    table = pd.DataFrame(rows)

    return Study("s3q6", words("robustness_of_the_phr_feedback_over"),
                 data, RobustnessNumbers(**numbers), finding, robustness_chart, table, subject=ac.full_name)
