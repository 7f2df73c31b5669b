"""Session 3 of the seed (§6): longitudinal response to a wind shear, modal form, handling
qualities and a state feedback on the PHR.

The trim point is chosen by :func:`~flightdyn.studies.points.choose_point` (status ok, every
eigenvalue of A4 in the left half plane, nearest to a cruise-like condition); every function
takes ``point=`` to override it.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from flightdyn.qualities.handling import check_category
from flightdyn.core.status import DEFAULT_CATEGORY, Status
from flightdyn.model.aircraft import require_aircraft
from flightdyn.core.constants import G0
from flightdyn.analysis.grid import trim_grid
from flightdyn.analysis.linear import linearize
from flightdyn.analysis.modes import modes
from flightdyn.records import trim_record
from flightdyn.simulation.period import oscillation_period
from flightdyn.simulation.trajectory import simulate_linear, wind_shear, wind_shear_deviation
from flightdyn.analysis.trim import trim
from flightdyn.studies.prose import in_languages, listed, numbers_listed, texts, words
from flightdyn.studies.base import Study
from flightdyn.studies.results import FeedbackNumbers, HandlingNumbers, ModalFormNumbers, ModeShapeNumbers, ModesAloneNumbers, OtherTrimNumbers, PhugoidResponseNumbers, ShortPeriodResponseNumbers
from flightdyn.studies.points import choose_point
from flightdyn.plotting.session3 import (feedback_response_chart, handling_levels_chart, modal_form_chart,
                                         mode_shapes_chart, modes_alone_chart, other_trim_chart, phugoid_response_chart,
                                         short_period_response_chart)

W_H = 2.0  # m/s, SPEC decision 7
LEVEL_NAMES = ("level_1", "level_2", "level_3", "worse")
_RESPONSE = (("V_a", 1.0, "va_mps"), ("alpha", 180 / np.pi, "alpha_deg"), ("theta", 180 / np.pi, "theta_deg"),
             ("q", 180 / np.pi, "q_degps"))


def _point(ac, point):
    return point or choose_point(trim_grid(ac).squeeze("aircraft", drop=True))


def _responses(tr, duration, dt):
    """Non-linear, linear A4 and linear A5 wind-shear responses from the same trim."""
    nl = wind_shear(tr, w_h=W_H, duration=duration, dt=dt)
    l4 = wind_shear(tr, w_h=W_H, duration=duration, dt=dt, linear=True, order=4)
    l5 = wind_shear(tr, w_h=W_H, duration=duration, dt=dt, linear=True, order=5)
    return nl, l4, l5


def _relative_error(a: xr.Dataset, b: xr.Dataset, name: str) -> float:
    """max |a − b| / max |b| on the deviations from the trim."""
    da, db = a[name].values, b[name].values
    scale = np.max(np.abs(db))
    return float(np.max(np.abs(da - db)) / scale) if scale > 0 else float("nan")


def q1_phugoid(aircraft, *, point: dict | None = None) -> Study:
    """Q1: non-linear vs linear wind-shear responses over 240 s, and the phugoid period three ways."""
    ac = require_aircraft(aircraft)
    point = _point(ac, point)
    tr = trim(ac, **point)
    lin = linearize(tr)
    md4, md5 = modes(lin), modes(lin, order=5)
    nl, l4, l5 = _responses(tr, 240.0, 0.05)
    period_sim = float(oscillation_period(nl.time, nl["V_a"].values))
    p4, p5 = float(md4.phugoid.period), float(md5.phugoid.period)
    lanchester = np.pi * np.sqrt(2.0) * tr.va / G0
    dn, d4, d5 = nl.deviations(), l4.deviations(), l5.deviations()
    err4 = {name: _relative_error(d4, dn, name) for name, _, _ in _RESPONSE}
    err5 = {name: _relative_error(d5, dn, name) for name, _, _ in _RESPONSE}
    lam = md4.phugoid.eigenvalue
    summary = {
        "chosen_trim": trim_record(tr),
        "phugoid": {"period_a4_s": p4, "period_a5_s": p5, "period_sim_s": period_sim},
    }
    numbers = {"point": point, "period_a4_s": p4, "period_a5_s": p5, "period_sim_s": period_sim,
               "lanchester_s": lanchester, "error_a4": err4, "error_a5": err5, "summary": summary,
               "phugoid_eigenvalue": complex(lam)}
    finding = texts("session3.q1_phugoid.finding", W_H=W_H, point_altitude=point['altitude'], point_mach=point['mach'],
                    point_static_margin=point['static_margin'], point_mass_coeff=point['mass_coeff'],
                    real_lam=lam.real, imag_lam=abs(lam.imag), p4=p4, period_sim=period_sim,
                    period_sim_p4=100 * (period_sim / p4 - 1), period_sim_p5=100 * (period_sim / p5 - 1), p5=p5,
                    lanchester=lanchester, period_sim_lanchester=100 * (period_sim / lanchester - 1),
                    err4_V_a=100 * err4['V_a'], err5_V_a=100 * err5['V_a'])
    table = pd.DataFrame({"source": ["A4 eigenvalues", "A5 eigenvalues (with h_G)", "non-linear simulation (measured)",
                                     "Lanchester π√2 V/g"],
                          "phugoid period (s)": [p4, p5, period_sim, lanchester]})
    data = xr.concat([nl.data, l4.data, l5.data], dim=xr.DataArray(["non-linear", "linear A4", "linear A5"], dims="model"))

    return Study("s3q1", words("wind_shear_response_over_240_s_the"),
                 data, PhugoidResponseNumbers(**numbers), finding, phugoid_response_chart, table.round(2), subject=ac.full_name)


def q2_short_period(aircraft, *, point: dict | None = None) -> Study:
    """Q2: the same responses over 10 s: the short period."""
    ac = require_aircraft(aircraft)
    point = _point(ac, point)
    tr = trim(ac, **point)
    md = modes(linearize(tr))
    nl, l4, _ = _responses(tr, 10.0, 0.01)
    dn, d4 = nl.deviations(), l4.deviations()
    err = {name: _relative_error(d4, dn, name) for name, _, _ in _RESPONSE}
    sp = md.short_period
    numbers = {"point": point, "error_a4": err, "sp_wn": float(sp.wn), "sp_zeta": float(sp.zeta), "sp_period": float(sp.period),
               "sp_t_half": float(sp.t_half)}
    damped = texts("session3.q2_short_period.well_damped" if sp.zeta >= 0.3 else "session3.q2_short_period.lightly_damped")
    finding = texts("session3.q2_short_period.finding", damped=damped, wn_sp=sp.wn,
                    zeta_sp=sp.zeta, period_sp=sp.period, t_half_sp=sp.t_half, err_alpha=100 * err['alpha'],
                    err_q=100 * err['q'], period_phugoid_sp=md.phugoid.period / sp.period)
    table = pd.DataFrame({"variable": list(err), "max |linear − non-linear| / max |non-linear|": list(err.values())})
    data = xr.concat([nl.data, l4.data], dim=xr.DataArray(["non-linear", "linear A4"], dims="model"))

    return Study("s3q2", words("wind_shear_response_over_10_s_the"),
                 data, ShortPeriodResponseNumbers(**numbers), finding, short_period_response_chart, table.round(4), subject=ac.full_name)


def other_point(ds: xr.Dataset, point: dict) -> dict:
    """A second trim for Q3: same m_s and k_m, the lowest altitude and the lowest Mach of the grid
    where the trim is ok and stable (falling back to the nearest such point)."""
    target = dict(point, altitude=float(ds.altitude.min()), mach=float(ds.mach.values[min(1, ds.mach.size - 1)]))
    return choose_point(ds, preferred=target)


def q3_other_trim(aircraft, *, point: dict | None = None, other: dict | None = None) -> Study:
    """Q3: the linear model of one trim against the non-linear model started at another trim.

    Every run starts from the same physical perturbation, the wind shear at the other trim (Δα = atan(W_h / V_a)
    of that trim, SPEC decision 7): the non-linear model; the 5-state linear model of that trim, the baseline
    (the one the non-linear run follows, Q1; A4 alone is kept for the record); the 5-state model of the
    first trim, borrowed. The borrowed model started from its own trim's Δα is run apart: its difference
    from the borrowed run is the initial condition's, not the model's.
    """
    ac = require_aircraft(aircraft)
    ds = trim_grid(ac).squeeze("aircraft", drop=True)
    point = point or choose_point(ds)
    other = other or other_point(ds, point)
    tr1, tr2 = trim(ac, **point), trim(ac, **other)
    start, first_start = wind_shear_deviation(tr2, w_h=W_H), wind_shear_deviation(tr1, w_h=W_H)
    lin1, lin2 = linearize(tr1), linearize(tr2)

    def linear(lin, deviation, order):
        return simulate_linear(lin, duration=240.0, dt=0.05, initial_deviation=deviation, order=order).deviations()

    runs = {"nonlinear": wind_shear(tr2, w_h=W_H, duration=240.0, dt=0.05).deviations(),
            "own_trim": linear(lin2, start, 5), "borrowed": linear(lin1, start, 5),
            "borrowed_own_start": linear(lin1, first_start, 5), "own_trim_a4": linear(lin2, start, 4)}
    errors = {key: {name: _relative_error(run, runs["nonlinear"], name) for name, _, _ in _RESPONSE}
              for key, run in runs.items() if key != "nonlinear"}
    numbers = {"point": point, "other": other, "alpha_start_rad": float(start[3]),
               "alpha_start_first_trim_rad": float(first_start[3]), "error_own_trim": errors["own_trim"],
               "error_wrong_trim": errors["borrowed"], "error_wrong_trim_own_start": errors["borrowed_own_start"],
               "error_own_trim_a4": errors["own_trim_a4"]}
    p, o, own, wrong, first = point, other, errors["own_trim"], errors["borrowed"], errors["borrowed_own_start"]
    poor = wrong["V_a"] > 1.5 * own["V_a"] or wrong["alpha"] > 1.5 * own["alpha"]
    verdict = texts("session3.q3_other_trim.poor" if poor else "session3.q3_other_trim.not_worse")
    finding = texts("session3.q3_other_trim.finding", p_altitude=p["altitude"], p_mach=p["mach"],
                    o_altitude=o["altitude"], o_mach=o["mach"], alpha_start=float(start[3]),
                    alpha_first=float(first_start[3]), verdict=verdict, right_V_a=100 * own["V_a"],
                    right_alpha=100 * own["alpha"], a4_V_a=100 * errors["own_trim_a4"]["V_a"],
                    wrong_V_a=100 * wrong["V_a"], wrong_theta=100 * wrong["theta"], wrong_alpha=100 * wrong["alpha"],
                    first_alpha=100 * first["alpha"], first_V_a=100 * first["V_a"])
    symbols = {"V_a": "V_a", "alpha": "α", "theta": "θ", "q": "q"}
    table = pd.DataFrame({"variable": [symbols[name] for name in own],
                          **{f"error_{key}_pct": [100 * v for v in errors[key].values()] for key in
                             ("own_trim", "borrowed", "borrowed_own_start", "own_trim_a4")}})
    data = xr.concat([runs[k] for k in ("nonlinear", "own_trim", "borrowed", "borrowed_own_start")],
                     dim=xr.DataArray(["nonlinear", "own_trim", "borrowed", "borrowed_own_start"], dims="model"))

    return Study("s3q3", words("a_linear_model_away_from_its_trim"),
                 data, OtherTrimNumbers(**numbers), finding, other_trim_chart, table.round(1), subject=ac.full_name)


def q4_modal_form(aircraft, *, point: dict | None = None) -> Study:
    """Q4: modal (real block-diagonal) form of {A4, B4}, stability and controllability."""
    from flightdyn.analysis.stability import analyze_stability

    ac = require_aircraft(aircraft)
    point = _point(ac, point)
    tr = trim(ac, **point)
    lin = linearize(tr)
    an = analyze_stability(lin)
    mf, st = an.modal, an.stability
    rows = []
    for k, (name, lam) in enumerate(zip(mf.block_names, mf.block_eigenvalues)):
        rows.append({"mode": name, "eigenvalue": f"{lam.real:.5f} ± {abs(lam.imag):.5f}j" if lam.imag else f"{lam.real:.5f}",
                     "pbh_rank_phr": int(an.phr.pbh_rank[k]), "pbh_rank_both": int(an.both.pbh_rank[k]),
                     "|T⁻¹B| δ_PHR": float(an.phr.modal_input_gain[k, 0]),
                     "|T⁻¹B| δ_th": float(an.both.modal_input_gain[k, 1])})
    table = pd.DataFrame(rows)
    numbers = {"point": point, "stable": bool(st.stable), "margin": float(st.margin), "kalman_rank_phr": an.phr.rank,
               "kalman_rank_both": an.both.rank, "modal_residual": float(mf.residual),
               "A_modal": mf.A_modal, "T": mf.T, "eigenvalues": mf.eigenvalues,
               "blocks": [{"name": name, "eigenvalue": lam} for name, lam in zip(mf.block_names, mf.block_eigenvalues)]}
    stable = texts("session3.q4_modal_form.stable" if st.stable else "session3.q4_modal_form.unstable")
    ctrl = texts("session3.q4_modal_form.controllable" if an.phr.controllable else "session3.q4_modal_form.not_controllable")
    finding = texts("session3.q4_modal_form.finding", residual_mf=mf.residual,
                    stable=stable, slowest_t_half_st=float(st.slowest_t_half),
                    rank_phr_an=an.phr.rank, rank_both_an=an.both.rank, ctrl=ctrl,
                    r_pbh_rank_phr=', '.join(str(int(r)) for r in an.phr.pbh_rank))
    data = xr.Dataset({"A4": (("row", "col"), lin.A4), "B4": (("row", "input"), lin.B4), "T": (("row", "col"), mf.T),
                       "A_modal": (("row", "col"), mf.A_modal), "B_modal": (("row", "input"), mf.B_modal)},
                      coords={"row": ["V_a", "alpha", "theta", "q"], "col": ["V_a", "alpha", "theta", "q"],
                              "input": ["dphr", "dth"]})

    return Study("s3q4", words("modal_form_stability_and"),
                 data, ModalFormNumbers(**numbers), finding, modal_form_chart, table.round(5), subject=ac.full_name)


def q4_mode_shapes(aircraft, *, point: dict | None = None) -> Study:
    """Q4, the shapes of the modes: each oscillatory mode of A4 as a phasor of its normalised eigenvector
    (θ = 1 rad at phase 0), with the participation factors (:func:`flightdyn.analysis.mode_shapes.mode_shapes`)."""
    from flightdyn.analysis.mode_shapes import mode_shapes

    ac = require_aircraft(aircraft)
    point = _point(ac, point)
    lin = linearize(trim(ac, **point))
    shapes = mode_shapes(lin)
    record = shapes.to_record()["A4"]
    ph, sp = record["phugoid"]["states"], record["short_period"]["states"]
    periods = {name: float(2 * np.pi / abs(shapes.shape(name, "A4").eigenvalue.imag)) for name in ("phugoid", "short_period")}
    numbers = {"point": point, "shapes": {k: record[k] for k in ("phugoid", "short_period")}, "periods": periods,
               "shapes_a5": shapes.to_record()["A5"]}
    finding = texts("session3.q4_mode_shapes.finding", ph_v=ph["V_a"]["magnitude"], ph_v_phase=ph["V_a"]["phase_deg"],
                    ph_alpha=ph["alpha"]["magnitude"], sp_alpha=sp["alpha"]["magnitude"],
                    sp_alpha_phase=sp["alpha"]["phase_deg"], sp_v=sp["V_a"]["magnitude"],
                    ph_period=periods["phugoid"], sp_period=periods["short_period"],
                    period_ratio=periods["phugoid"] / periods["short_period"])
    symbols = {"V_a": "V_a/V_e", "alpha": "α", "theta": "θ", "q": "q c̄/(2V_e)"}  # the phasors' dimensionless states
    rows = [{"mode": mode.replace("_", " "), "state": symbols[state], "magnitude": v["magnitude"],
             "phase_deg": v["phase_deg"], "participation": v["participation"]} for mode in ("phugoid", "short_period")
            for state, v in record[mode]["states"].items()]
    return Study("s3q4b", words("mode_shapes_phasors"), None, ModeShapeNumbers(**numbers), finding, mode_shapes_chart,
                 pd.DataFrame(rows).round(5), subject=ac.full_name)


#: The amplitude ε of the single-mode runs of the report (rad of θ for an oscillatory mode).
MODE_ALONE_AMPLITUDE = 0.01


def q4_modes_alone(aircraft, *, point: dict | None = None) -> Study:
    """Q4, each mode alone on the non-linear model: the runs started from x_e + Re(ε v) for the phugoid and the
    short period of A5 (the model the non-linear one linearises to), and Q1's wind shear, each as its modal
    coordinates over time (:func:`flightdyn.simulation.excitation.excite_mode`)."""
    from flightdyn.analysis.mode_shapes import STATES, modal_coordinates, mode_shapes
    from flightdyn.simulation.excitation import excite_mode

    ac = require_aircraft(aircraft)
    point = _point(ac, point)
    tr = trim(ac, **point)
    runs = {mode: excite_mode(tr, mode, MODE_ALONE_AMPLITUDE) for mode in ("phugoid", "short_period")}
    shear = wind_shear(tr, w_h=W_H, duration=240.0, dt=0.25).deviations()
    shapes = mode_shapes(linearize(tr))
    dalpha = float(shear["alpha"].values[0])
    coordinates = modal_coordinates(shapes, np.stack([shear[k].values for k in STATES["A5"]], axis=-1), "A5")
    series = {mode: {"time_s": run.nonlinear.data.time.values,
                     **{f"{name}": np.abs(c) / run.amplitude for name, c in run.modal_nonlinear.items()}}
              for mode, run in runs.items()}
    series["wind_shear"] = {"time_s": shear.time.values, **{name: np.abs(c) / abs(dalpha) for name, c in coordinates.items()}}
    numbers = {"point": point, "amplitude_rad": MODE_ALONE_AMPLITUDE, "series": series,
               "leak": {mode: run.leak("nonlinear") for mode, run in runs.items()},
               "wind_shear_dalpha_rad": dalpha,
               "wind_shear_start": {name: float(np.abs(c[0]) / abs(dalpha)) for name, c in coordinates.items()}}
    start = numbers["wind_shear_start"]
    finding = texts("session3.q4_modes_alone.finding", eps=MODE_ALONE_AMPLITUDE, leak_ph=numbers["leak"]["phugoid"],
                    leak_sp=numbers["leak"]["short_period"], dalpha_deg=float(np.rad2deg(dalpha)),
                    sp0=start["short_period"], ph0=start["phugoid"])
    return Study("s3q4c", words("modes_alone_non_linear"), None, ModesAloneNumbers(**numbers), finding, modes_alone_chart, None,
                 subject=ac.full_name)


def q5_handling(aircraft, *, category: str = DEFAULT_CATEGORY) -> Study:
    """Q5 (first part): MIL-F-8785C levels on the ok points, on A4 and on the 5-state model
    (SPEC decisions 10 and 14), categories A, B and C; feedback where either model fails Level 1."""
    category = check_category(category)  # a plain "A", "B" or "C" for the files' attributes
    from flightdyn.qualities.handling import handling_dataset
    from flightdyn.studies.session3_feedback import both_models

    ac = require_aircraft(aircraft)
    ds = trim_grid(ac, include_matrices=True)
    levels = handling_dataset(ds, aircraft=ac)
    models = both_models(ds, ac, category=category)
    ok = models["ok"]
    n_ok, n_tl = int(ok.sum()), int((ds.status.values == Status.THRUST_LIMITED).sum())
    counts = {}
    for cat in levels.category.values:
        overall = levels["level_overall"].sel(category=cat).values[0][ok]
        counts[str(cat)] = {name: int((overall == k).sum()) for k, name in zip((1, 2, 3, 4), LEVEL_NAMES)}
    crit = models["criteria"]
    fails = int(models["fail"].sum())
    closed = models["closed_counts"]
    tl = (ds.status.values[0] == Status.THRUST_LIMITED)
    tl_fail = int((tl & (np.asarray(models["levels_a5"].overall) > 1)).sum())
    tl_fail4 = int((tl & (np.asarray(models["levels_a4"].overall) > 1)).sum())
    handling_counts = {m: crit[m]["overall"] for m in ("a4", "a5")}
    numbers = {"category": category, "level_counts": counts, "criteria_counts": crit, "fail_level1": fails,
               "brought_to_level1": {m: closed[m]["level_1"] for m in closed}, "ok_points": n_ok,
               "thrust_limited_points": n_tl, "thrust_limited_failing": {"a4": tl_fail4, "a5": tl_fail},
               "stabiliser_rate": models["rate_check"], "summary": {"handling_counts": handling_counts}}

    criteria = {"phugoid": "session3.q5_handling.phugoid", "sp_damping": "session3.q5_handling.sp_damping",
                "sp_frequency": "session3.q5_handling.sp_frequency"}
    semicolons = words("semicolon")
    crit_lines = listed("session3.q5_handling.criterion",
                        [{"criterion": texts(text_id), **_prefixed("a4", crit["a4"][name]), **_prefixed("a5", crit["a5"][name])}
                         for name, text_id in criteria.items()], sep=semicolons)
    a4, a5 = handling_counts["a4"], handling_counts["a5"]
    categories = listed("session3.q5_handling.category", [{"category": c, **v} for c, v in counts.items()], sep=semicolons)
    finding = texts("session3.q5_handling.finding", category=category, n_ok=n_ok, n_tl=n_tl, tl_fail=tl_fail,
                    tl_fail4=tl_fail4, **_prefixed("a4", a4), **_prefixed("a5", a5), criteria=crit_lines,
                    categories=categories, fails=fails, **_prefixed("a4_closed", closed["a4"]),
                    **_prefixed("a5_closed", closed["a5"]), rate=_rate_check(models["rate_check"]))
    readable = {"overall": "overall", "phugoid": "phugoid", "sp_damping": "short-period damping",
                "sp_frequency": "short-period frequency (CAP)"}
    table = pd.DataFrame([{"model": "A4" if m == "a4" else "A5 (h_G)", "criterion": readable[name],
                           **{label: crit[m][name][key] for key, label in zip(LEVEL_NAMES, ("Level 1", "Level 2", "Level 3",
                                                                                            "worse than Level 3"))}}
                          for m in ("a4", "a5") for name in crit[m]])

    # what the chart draws: the 5-state model's levels on the ok points, open loop and closed on the failing ones
    numbers.update(open_loop_levels=models["levels_a5"].masked(ok), closed_loop_levels=models["closed_a5"].masked(models["fail"]))
    return Study("s3q5a", words("handling_qualities_on_the_ok_points"),
                 levels, HandlingNumbers(**numbers), finding, handling_levels_chart, table, subject=ac.full_name)


def _prefixed(prefix: str, values: dict) -> dict:
    """``values`` with their names prefixed: ``{"level_1": 3}`` → ``{"a4_level_1": 3}`` (placeholders of one text)."""
    return {f"{prefix}_{name}": value for name, value in values.items()}


def reason_text(targets):
    """The target poles of a design in words, ``{lang: text}`` (a :class:`~flightdyn.studies.prose.Said`):
    (ω_n, ζ) of the short period and of the phugoid."""
    return texts("session3.q5_feedback.targets", sp_wn=targets.sp_wn, sp_zeta=targets.sp_zeta, ph_wn=targets.ph_wn,
                 ph_zeta=targets.ph_zeta)


#: Longest time at the stabiliser's rate limit (s) for which a law is still said to be followed: one short
#: period's tenth at the seed's fastest (about 5 s).
BRIEF_RATE_LIMIT_S = 0.5


def _rate_said(rate: dict):
    """Whether a law flown through the stabiliser reaches its rate limit, and for how long, in words."""
    brief = rate["median_time_at_rate_limit_s"] <= BRIEF_RATE_LIMIT_S
    return texts("session3.q5_feedback.rate_free" if not rate["rate_saturated"] else
                 "session3.q5_feedback.rate_brief" if brief else "session3.q5_feedback.rate_limited",
                 rate_deg=rate["rate_limit_deg_s"], time_s=rate["median_time_at_rate_limit_s"])


def _rate_check(rate: dict):
    """The failing points' closed loops flown through the stabiliser at its rate, in words ("" if none was flown)."""
    if not rate["flown"]:
        return ""
    if not rate["rate_saturated"]:
        return texts("session3.q5_handling.rate_check_free", rate_deg=rate["rate_limit_deg_s"], flown=rate["flown"])
    how_many = texts("session3.q5_handling.all_loops" if rate["rate_saturated"] == rate["flown"] else
                     "session3.q5_handling.some_loops",
                     rate_saturated=rate["rate_saturated"], flown=rate["flown"])
    return texts("session3.q5_handling.rate_check", rate_deg=rate["rate_limit_deg_s"], how_many=how_many,
                 time_s=rate["median_time_at_rate_limit_s"])


#: Phugoid damping aimed at by the demonstration design at the chosen trim: well inside Level 1
#: (ζ_ph >= 0.04), so that the non-linear response visibly returns to the trim within 240 s.
DEMO_PHUGOID_ZETA = 0.5


def q5_feedback(aircraft, *, point: dict | None = None, category: str = DEFAULT_CATEGORY, ph_zeta_min: float = DEMO_PHUGOID_ZETA) -> Study:
    """Q5 (second part): the PHR feedback at the chosen trim, proven on the linear and non-linear models.

    The targets follow :func:`~flightdyn.qualities.control_design.level1_targets` with the phugoid damping
    raised to at least ``ph_zeta_min`` (default 0.5).
    """
    category = check_category(category)  # a plain "A", "B" or "C" for the files' attributes
    from flightdyn.qualities.control_design import design_phr_feedback

    ac = require_aircraft(aircraft)
    point = _point(ac, point)
    tr = trim(ac, **point)
    lin = linearize(tr)
    design = design_phr_feedback(tr, category=category, ph_zeta_min=ph_zeta_min)
    k = design.K
    # The same law on the 5-state model (h_G kept, no gain on it): the slow altitude mode stays.
    a5_closed = lin.A5 - lin.B5[:, :1] @ np.concatenate([[0.0], k])[None, :]
    e5 = np.linalg.eigvals(a5_closed)
    slow = e5[np.argmin(np.abs(e5))]
    open_nl = wind_shear(tr, w_h=W_H, duration=240.0, dt=0.05)
    closed_nl = wind_shear(tr, w_h=W_H, duration=240.0, dt=0.05, feedback=k)
    closed_lin = wind_shear(tr, w_h=W_H, duration=240.0, dt=0.05, linear=True, order=4, feedback=k)
    dev_open, dev_closed = open_nl.deviations(), closed_nl.deviations()
    final = {name: float(abs(dev_closed[name].values[-1])) for name in ("V_a", "alpha", "theta", "q")}
    peak = {name: float(np.max(np.abs(dev_closed[name].values))) for name in ("V_a", "alpha", "theta", "q")}
    decay = {name: final[name] / peak[name] for name in final}
    open_final = {name: float(abs(dev_open[name].values[-1])) / float(np.max(np.abs(dev_open[name].values)))
                  for name in final}
    dphr_dev = dev_closed["dphr"].values
    lin_err = {name: _relative_error(closed_lin.deviations(), dev_closed, name) for name in final}
    placement = float(design.placement_error)
    from flightdyn.studies.session3_feedback import point_levels, stabiliser_rate_check

    lvl = point_levels(tr, lin, k, category)
    rate = stabiliser_rate_check(tr, k)  # the same law through the stabiliser, rate-limited as the A320's
    summary = {"feedback": {"K": [float(v) for v in k],
                            "closed_loop_eigenvalues": [[float(e.real), float(e.imag)] for e in design.closed_loop_eigenvalues],
                            "target_poles": [[float(e.real), float(e.imag)] for e in design.target_poles],
                            "category": category}}
    numbers = {"point": point, "K": k, "placement_error": placement, "decay_closed": decay, "decay_open": open_final,
               "altitude_mode_eigenvalue": complex(slow), "closed_loop_a5_eigenvalues": e5,
               "dphr_peak_rad": float(np.max(np.abs(dphr_dev))), "linear_vs_nonlinear": lin_err,
               "levels_before": int(np.asarray(design.levels_before.overall)), "levels_after": int(np.asarray(design.levels_after.overall)),
               "summary": summary, "reason": design.targets.reason, "levels_both": lvl, "stabiliser_rate": rate}
    kstr = in_languages(numbers_listed, tuple(map(float, k)), ".4g")
    finding = texts("session3.q5_feedback.finding", gains=kstr, targets=reason_text(design.targets), placement=placement,
                    a4_open=lvl["a4"]["open"], a4_closed=lvl["a4"]["closed"], a5_open=lvl["a5"]["open"],
                    a5_closed=lvl["a5"]["closed"], category=category, va_pct=100 * decay["V_a"],
                    theta_pct=100 * decay["theta"], open_va_pct=100 * open_final["V_a"],
                    open_theta_pct=100 * open_final["theta"], dphr_peak_deg=np.rad2deg(numbers["dphr_peak_rad"]),
                    slow=slow.real, time_constant_min=-1 / slow.real / 60,
                    rate=_rate_said(rate))
    table = pd.DataFrame({"target pole": [f"{e.real:.5f} {e.imag:+.5f}j" for e in design.target_poles],
                          "closed-loop eigenvalue": [f"{e.real:.5f} {e.imag:+.5f}j" for e in design.closed_loop_eigenvalues],
                          "open-loop eigenvalue": [f"{e.real:.5f} {e.imag:+.5f}j" for e in design.open_loop_eigenvalues]})
    data = xr.concat([open_nl.data, closed_nl.data, closed_lin.data],
                     dim=xr.DataArray(["open loop", "closed loop", "closed loop (linear A4)"], dims="model"))

    return Study("s3q5b", words("phr_state_feedback_the_closed_loop"),
                 data, FeedbackNumbers(**numbers), finding, feedback_response_chart, table, subject=ac.full_name)


def session3(aircraft) -> list[Study]:
    """The questions of session 3, with the feedback at a failing point and its robustness."""
    from flightdyn.studies.session3_feedback import q5_failing_point, q6_robustness

    demo = q5_feedback(aircraft)
    return [q1_phugoid(aircraft), q2_short_period(aircraft), q3_other_trim(aircraft), q4_modal_form(aircraft), q4_mode_shapes(aircraft), q4_modes_alone(aircraft),
            q5_handling(aircraft), demo, q5_failing_point(aircraft), q6_robustness(aircraft, point=demo.numbers["point"])]
