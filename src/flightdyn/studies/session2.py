"""Session 2 of the seed (§5): trim on the 160-point grid, linearization, eigenvalues."""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from flightdyn.model.aircraft import require_aircraft
from flightdyn.model.atmosphere import density
from flightdyn.core.constants import G0
from flightdyn.analysis.grid import SEED_MASS_COEFFS, SEED_STATIC_MARGINS, trim_grid
from flightdyn.studies.prose import listed, texts, words
from flightdyn.model.propulsion import thrust
from flightdyn.studies.base import Study
from flightdyn.studies.results import EigenvalueMapNumbers, SmallAlphaNumbers, ThrustNeededNumbers, TrajectoryNumbers, TrimVsAltitudeNumbers
from flightdyn.studies.points import choose_point
from flightdyn.studies.session1 import alpha_axis, stall_alpha, trimmed_coefficients
from flightdyn.plotting.session2 import (eigenvalue_maps_chart, small_alpha_chart, thrust_needed_chart,
                                         trajectory_chart, trim_vs_altitude_chart)
from flightdyn.core.status import Status

Q1_MACHS = np.round(np.arange(0.30, 0.8501, 0.01), 2)
Q2_ALTITUDES = np.arange(3000.0, 10000.1, 250.0)


def _combos():
    return [(ms, km) for ms in SEED_STATIC_MARGINS for km in SEED_MASS_COEFFS]


def q1_thrust_needed(aircraft, *, altitudes=(3000.0, 10000.0), mach=Q1_MACHS) -> Study:
    """Q1: thrust needed for level flight vs Mach (from the trim), with F_max overlaid."""
    ac = require_aircraft(aircraft)
    ds = trim_grid(ac, altitude=list(altitudes), mach=list(mach), static_margin=list(SEED_STATIC_MARGINS),
                   mass_coeff=list(SEED_MASS_COEFFS)).squeeze("aircraft", drop=True)
    h = ds.altitude.values
    fmax = thrust(density(h)[:, None], ds.mach.values[None, :], 1.0, ac.max_thrust)
    ds["max_thrust"] = (("altitude", "mach"), fmax, {"units": "N", "long_name": "maximum available thrust"})
    ds["thrust_needed"] = (ds["dth"] * ds["max_thrust"]).assign_attrs(units="N", long_name="thrust needed for level flight")
    # Minimum thrust (max L/D speed) per curve and the feasible Mach band.
    from flightdyn.studies.session1 import max_lift_to_drag

    ld_max = {ms: max_lift_to_drag(ac, ms)[0] for ms in SEED_STATIC_MARGINS}
    rows = []
    for ms, km in _combos():
        for alt in h:
            sel = ds.sel(static_margin=ms, mass_coeff=km, altitude=alt)
            weight = float(sel.mass.values.ravel()[0]) * G0 if "mass" in sel else np.nan
            need = sel.thrust_needed.values
            ok = sel.status.values == Status.OK
            i = int(np.nanargmin(need)) if np.isfinite(need).any() else None
            rows.append({"m_s": ms, "k_m": km, "altitude (m)": alt,
                         "min thrust needed (kN)": need[i] / 1e3 if i is not None else np.nan,
                         "at Mach": sel.mach.values[i] if i is not None else np.nan,
                         "thrust needed at (L/D)max, W/(L/D)max (kN)": weight / ld_max[ms] / 1e3,
                         "feasible Mach": (f"{sel.mach.values[ok].min():.2f}–{sel.mach.values[ok].max():.2f}" if ok.any() else "none")})
    table = pd.DataFrame(rows)
    numbers = {"rows": rows}
    worst = table.sort_values("min thrust needed (kN)").iloc[-1]
    pair = table[(table.m_s == worst["m_s"]) & (table.k_m == worst["k_m"])]
    mins = listed("session2.q1_thrust_needed.minimum", [{"thrust": r["min thrust needed (kN)"], "altitude": r["altitude (m)"]}
                                                         for _, r in pair.iterrows()])
    w_ld = float(pair.iloc[0]["thrust needed at (L/D)max, W/(L/D)max (kN)"])
    minimum = texts("session2.q1_thrust_needed.min", worst_m_s=worst['m_s'], worst_k_m=worst['k_m'], mins=mins,
                    w_ld=w_ld)
    finding = texts("session2.q1_thrust_needed.finding", worst_m_s=worst['m_s'], worst_k_m=worst['k_m'],
                    worst_min_thrust_needed_kN=worst['min thrust needed (kN)'], worst_altitude_m=worst['altitude (m)'],
                    min=minimum)

    return Study("s2q1", words("thrust_needed_for_level_flight_vs"),
                 ds, ThrustNeededNumbers(**numbers), finding, thrust_needed_chart, table, subject=ac.full_name)


def q2_trim_vs_altitude(aircraft, *, machs=(0.4, 0.8), altitudes=Q2_ALTITUDES) -> Study:
    """Q2: α_e, δ_PHRe and δ_th,e vs altitude for two Mach numbers, per (m_s, k_m), statuses shown."""
    ac = require_aircraft(aircraft)
    ds = trim_grid(ac, altitude=list(altitudes), mach=list(machs), static_margin=list(SEED_STATIC_MARGINS),
                   mass_coeff=list(SEED_MASS_COEFFS)).squeeze("aircraft", drop=True)
    rows = []
    for ms, km in _combos():
        for m in machs:
            sel = ds.sel(static_margin=ms, mass_coeff=km, mach=m)
            st = sel.status.values
            rows.append({"m_s": ms, "k_m": km, "Mach": m,
                         "α_e (deg) at 3000 / 10000 m": _pair(np.rad2deg(sel.alpha.values)),
                         "δ_PHRe (deg)": _pair(np.rad2deg(sel.dphr.values)),
                         "δ_th": _pair(sel.dth.values),
                         "no equilibrium above (m)": (f"{sel.altitude.values[st == 'no-equilibrium'].min():.0f}"
                                                      if (st == Status.NO_EQUILIBRIUM).any() else "-"),
                         "thrust-limited at (m)": (_span(sel.altitude.values[st == Status.THRUST_LIMITED]))})
    trend = {}
    for m in machs:
        for name in ("alpha", "dth"):
            changes = []
            for ms, km in _combos():
                v = ds[name].sel(static_margin=ms, mass_coeff=km, mach=m).values
                v = v[np.isfinite(v)]
                if v.size > 1:
                    changes.append(v[-1] - v[0])
            trend[(m, name)] = float(np.mean(np.sign(changes))) if changes else 0.0
    numbers = {"rows": rows, "trend_sign": {f"M{m:g} {n}": v for (m, n), v in trend.items()}}

    def word(value):
        return texts("session2.q2_trim_vs_altitude.grows" if value > 0.5 else
                     "session2.q2_trim_vs_altitude.falls" if value < -0.5 else "session2.q2_trim_vs_altitude.varies")

    def trends(name):
        kinds = {int(np.sign(trend[(m, name)])) if abs(trend[(m, name)]) > 0.5 else 0 for m in machs}
        if len(kinds) == 1:  # one trend at every Mach number: said once
            return texts("session2.q2_trim_vs_altitude.same_trend", word=word(trend[(machs[0], name)]))
        return listed("session2.q2_trim_vs_altitude.trend", [{"word": word(trend[(m, name)]), "mach": m} for m in machs])

    limits = listed("session2.q2_trim_vs_altitude.limit",
                    [{"m_s": r["m_s"], "k_m": r["k_m"], "mach": r["Mach"], "above": r["no equilibrium above (m)"]}
                     for r in rows if r["no equilibrium above (m)"] != "-"],
                    sep="; ", empty="session2.q2_trim_vs_altitude.no_limit")
    finding = texts("session2.q2_trim_vs_altitude.finding", alpha=trends("alpha"), dth=trends("dth"), limit=limits)

    return Study("s2q2", words("trim_values_vs_altitude"),
                 ds, TrimVsAltitudeNumbers(**numbers), finding, trim_vs_altitude_chart, pd.DataFrame(rows), subject=ac.full_name)


def _pair(values):
    a, b = values[0], values[-1]
    f = lambda v: "-" if not np.isfinite(v) else f"{v:.3g}"
    return f"{f(a)} / {f(b)}"


def _span(values):
    return "-" if values.size == 0 else f"{values.min():.0f}–{values.max():.0f}"


def small_alpha_estimate(ac, altitude, mach, static_margin, mass_coeff):
    """Session 2 Q3: trim by the graphical method, from the session-1 curves (vectorised).

    C_L = m g / (½ ρ V² S) (lift equation of α̇ = 0 with α small, F sin α neglected); α_e read on the
    trimmed-lift curve C_Le(α) (session 1 Q5) by interpolation on its front side; δ_PHRe read on
    δ_PHRe(α) (Q4); C_De read on the trimmed polar (Q6), then δ_th = ½ ρ V² S C_De / F_max.
    """
    from flightdyn.model.aerodynamics import trim_dphr
    from flightdyn.model.aircraft import configure
    from flightdyn.model.atmosphere import speed_of_sound

    ac = require_aircraft(ac)
    cfg = configure(ac, static_margin=static_margin, mass_coeff=mass_coeff)
    va = mach * speed_of_sound(altitude)
    qs = 0.5 * density(altitude) * va**2 * ac.wing_area
    cl = float(cfg.mass) * G0 / qs
    alpha = alpha_axis(3001)
    cle, cde = trimmed_coefficients(ac, alpha, static_margin)
    front = alpha <= stall_alpha(ac, static_margin=static_margin, trimmed=True)
    if cl > cle[front].max():
        return {"cl": cl, "alpha": np.nan, "dphr": np.nan, "dth": np.nan}
    alpha_e = float(np.interp(cl, cle[front], alpha[front]))
    dphr_curve = trim_dphr(alpha, 0.0, 200.0, cfg)
    cd = float(np.interp(alpha_e, alpha, cde))
    fmax = float(thrust(density(altitude), mach, 1.0, ac.max_thrust))
    return {"cl": cl, "alpha": alpha_e, "dphr": float(np.interp(alpha_e, alpha, dphr_curve)), "dth": qs * cd / fmax}


def q3_small_alpha(aircraft, *, point: dict | None = None) -> Study:
    """Q3: the small-α (graphical) method against the numerical trim, on the chosen point and the grid."""
    ac = require_aircraft(aircraft)
    ds = trim_grid(ac).squeeze("aircraft", drop=True)
    point = point or choose_point(ds)
    rows = []
    flat = ds.stack(p=("altitude", "mach", "static_margin", "mass_coeff"))
    for i, (h, m, ms, km) in enumerate(flat.indexes["p"]):
        if flat.status.values[i] != Status.OK:
            continue
        est = small_alpha_estimate(ac, h, m, ms, km)
        rows.append({"altitude": h, "mach": m, "static_margin": ms, "mass_coeff": km, "cl_small": est["cl"],
                     "cl_trim": float(flat.cl.values[i]), "alpha_small": est["alpha"], "alpha_trim": float(flat.alpha.values[i]),
                     "dphr_small": est["dphr"], "dphr_trim": float(flat.dphr.values[i]),
                     "dth_small": est["dth"], "dth_trim": float(flat.dth.values[i])})
    frame = pd.DataFrame(rows)
    chosen = frame[(frame.altitude == point["altitude"]) & (frame.mach == point["mach"])
                   & (frame.static_margin == point["static_margin"]) & (frame.mass_coeff == point["mass_coeff"])].iloc[0]
    err = {k: float(np.nanmax(np.abs(frame[f"{k}_small"] - frame[f"{k}_trim"]))) for k in ("alpha", "dphr")}
    err["dth_rel"] = float(np.nanmax(np.abs(frame.dth_small / frame.dth_trim - 1)))
    err["cl_rel"] = float(np.nanmax(np.abs(frame.cl_small / frame.cl_trim - 1)))
    unsolved = frame[~np.isfinite(frame.alpha_small)]
    solved = len(frame) - len(unsolved)
    numbers = {"point": point, "chosen": chosen.to_dict(), "max_errors": err, "ok_points": len(frame),
               "solved_points": solved, "unsolved": unsolved[["altitude", "mach", "static_margin", "mass_coeff"]].to_dict("records")}
    why = texts("session2.q3_small_alpha.why", unsolved=len(unsolved), ok=len(frame)) if len(unsolved) else ""
    c = chosen
    finding = texts("session2.q3_small_alpha.finding", point_altitude=point['altitude'], point_mach=point['mach'],
                    point_static_margin=point['static_margin'], point_mass_coeff=point['mass_coeff'],
                    cl_small_c=c.cl_small, cl_trim_c=c.cl_trim, alpha_small_c=np.rad2deg(c.alpha_small),
                    alpha_trim_c=np.rad2deg(c.alpha_trim), dphr_small_c=np.rad2deg(c.dphr_small),
                    dphr_trim_c=np.rad2deg(c.dphr_trim), dth_small_c=c.dth_small, dth_trim_c=c.dth_trim,
                    why=why, solved=solved, err_alpha=np.rad2deg(err['alpha']),
                    err_dphr=np.rad2deg(err['dphr']), err_dth_rel=100 * err['dth_rel'])
    table = pd.DataFrame({
        "quantity": ["C_L", "α_e (deg)", "δ_PHRe (deg)", "δ_th"],
        "small-α method": [c.cl_small, np.rad2deg(c.alpha_small), np.rad2deg(c.dphr_small), c.dth_small],
        "numerical trim": [c.cl_trim, np.rad2deg(c.alpha_trim), np.rad2deg(c.dphr_trim), c.dth_trim],
    })

    alpha = alpha_axis()  # the graphical reading: the trimmed-lift curve at the point's static margin
    numbers["trimmed_lift_curve"] = {"alpha_rad": alpha, "cle": trimmed_coefficients(ac, alpha, point["static_margin"])[0]}
    return Study("s2q3", words("small_angle_of_attack_method_vs"),
                 frame, SmallAlphaNumbers(**numbers), finding, small_alpha_chart, table, subject=ac.full_name)


_PARAMS = ("altitude", "mach", "static_margin", "mass_coeff")
_QUANTITIES = (("sp_wn", "ω_sp"), ("sp_zeta", "ζ_sp"), ("ph_wn", "ω_ph"), ("ph_zeta", "ζ_ph"))


def eigen_trends(ds: xr.Dataset) -> pd.DataFrame:
    """For each parameter and mode quantity: the mean ratio (highest / lowest parameter value) over
    pairs of points that differ only in that parameter, and the share of pairs where it increases."""
    rows = []
    for p in _PARAMS:
        lo, hi = ds.isel({p: 0}), ds.isel({p: -1})
        both = lo.status.isin([Status.OK, Status.THRUST_LIMITED]) & hi.status.isin([Status.OK, Status.THRUST_LIMITED])
        for var, label in _QUANTITIES:
            a, b = lo[var].where(both).values.ravel(), hi[var].where(both).values.ravel()
            keep = np.isfinite(a) & np.isfinite(b)
            rows.append({"parameter": p, "quantity": label, "from": float(ds[p].values[0]), "to": float(ds[p].values[-1]),
                         "pairs": int(keep.sum()),
                         "mean ratio": float(np.mean(b[keep] / a[keep])) if keep.any() else np.nan,
                         "share increasing": float(np.mean(b[keep] > a[keep])) if keep.any() else np.nan})
    return pd.DataFrame(rows)


def q5_eigenvalues(aircraft) -> Study:
    """Q5: eigenvalues of A4 on the 160 seed points, coloured by each parameter, with the trends."""
    ac = require_aircraft(aircraft)
    ds = trim_grid(ac).squeeze("aircraft", drop=True)
    trends = eigen_trends(ds)
    counts = {k: int(v) for k, v in zip(*np.unique(ds.status.values, return_counts=True))}
    has = ds.status != Status.NO_EQUILIBRIUM
    unstable = int((has & (np.real(ds.eigenvalues) > 0).any("eig")).sum())
    all_complex = bool((ds.sp_oscillatory.where(has, True) & ds.ph_oscillatory.where(has, True)).all())
    pairs = texts("session2.q5_eigenvalues.all_complex" if all_complex else "session2.q5_eigenvalues.some_real")

    def verb(share):
        return texts("session2.q5_eigenvalues.increases" if share >= 0.75 else
                     "session2.q5_eigenvalues.decreases" if share <= 0.25 else "session2.q5_eigenvalues.varies")

    def parameter(p):
        sub = trends[trends.parameter == p]
        changes = listed("session2.q5_eigenvalues.change",
                         [{"quantity": r["quantity"], "verb": verb(r["share increasing"]), "ratio": r["mean ratio"]}
                          for _, r in sub.iterrows() if np.isfinite(r["mean ratio"])])
        key = p if p in ("altitude", "static_margin", "mass_coeff") else "mach"
        return {"name": words(key), "lo": sub.iloc[0]["from"], "hi": sub.iloc[0]["to"],
                "changes": changes}

    phrase = listed("session2.q5_eigenvalues.parameter", [parameter(p) for p in _PARAMS], sep="; ")

    from flightdyn.model.atmosphere import speed_of_sound
    from flightdyn.analysis.linear import linearize
    from flightdyn.analysis.trim import trim

    point = choose_point(ds)
    lin = linearize(trim(ac, **point))
    names4 = ["V_a", "α", "θ", "q"]
    matrices = pd.DataFrame(np.hstack([lin.A4, lin.B4]), index=[f"d{n}/dt" for n in names4],
                            columns=names4 + ["δ_PHR", "δ_th"])
    matrices.index.name = (f"A4 | B4 ({point['altitude']:.0f} m, M {point['mach']:g}, m_s {point['static_margin']:g}, "
                           f"k_m {point['mass_coeff']:g})")
    h_lo, h_hi = float(ds.altitude.values[0]), float(ds.altitude.values[-1])
    lanchester_ratio = float(speed_of_sound(h_lo) / speed_of_sound(h_hi))  # ω_ph ∝ 1/V at constant Mach
    row = trends[(trends.parameter == "altitude") & (trends.quantity == "ω_ph")].iloc[0]
    measured_ratio = float(row["mean ratio"])
    numbers = {"status_counts": counts, "unstable_points": unstable, "trends": trends.to_dict("records"),
               "point": point, "A4": lin.A4, "B4": lin.B4, "lanchester_altitude_ratio": lanchester_ratio,
               "phugoid_altitude_ratio": measured_ratio}

    finding = texts("session2.q5_eigenvalues.finding", with_equilibrium=counts.get('ok', 0) + counts.get('thrust-limited', 0),
                    without_equilibrium=counts.get('no-equilibrium', 0), unstable=unstable, pairs=pairs,
                    phrase=phrase, h_lo=h_lo, h_hi=h_hi, lanchester_ratio=lanchester_ratio,
                    measured_ratio=measured_ratio)
    return Study("s2q5", words("eigenvalues_of_a4_on_the_160_trim"),
                 ds, EigenvalueMapNumbers(**numbers), finding, eigenvalue_maps_chart, [trends.round(3), matrices], subject=ac.full_name)


def q4_trajectory(aircraft, *, point: dict | None = None, duration: float = 100.0) -> Study:
    """Q4: the non-linear model flown for 100 s from the trim point of Q3, and how far it drifts."""
    from flightdyn.simulation.trajectory import simulate
    from flightdyn.analysis.trim import trim

    ac = require_aircraft(aircraft)
    point = point or choose_point(trim_grid(ac).squeeze("aircraft", drop=True))
    tr = trim(ac, **point)
    res = simulate(tr, duration=duration, dt=0.5, rtol=1e-11)
    dev = res.deviations()
    drift = {name: float(np.abs(dev[name].values).max()) for name in ("h_G", "V_a", "alpha", "theta", "q")}
    relative = {"V_a": drift["V_a"] / tr.va, "alpha": drift["alpha"] / abs(tr.alpha)}
    numbers = {"point": point, "drift": drift, "relative_drift": relative, "distance_m": float(res["x_G"].values[-1]),
               "success": res.success}
    finding = texts("session2.q4_trajectory.finding", point_altitude=point['altitude'], point_mach=point['mach'],
                    point_static_margin=point['static_margin'], point_mass_coeff=point['mass_coeff'],
                    duration=duration, res_x_G=res['x_G'].values[-1] / 1000, drift_h_G=drift['h_G'],
                    drift_V_a=drift['V_a'], relative_V_a=relative['V_a'], drift_alpha=np.rad2deg(drift['alpha']))
    table = pd.DataFrame({"state": list(drift), "max |deviation| over 100 s": list(drift.values()),
                          "unit": ["m", "m/s", "rad", "rad", "rad/s"]})

    return Study("s2q4", texts("session2.q4_trajectory.title", duration=duration),
                 res.data, TrajectoryNumbers(**numbers), finding, trajectory_chart, table, subject=ac.full_name)


def session2(aircraft) -> list[Study]:
    """The questions of session 2."""
    return [q1_thrust_needed(aircraft), q2_trim_vs_altitude(aircraft), q3_small_alpha(aircraft), q4_trajectory(aircraft),
            q5_eigenvalues(aircraft)]
