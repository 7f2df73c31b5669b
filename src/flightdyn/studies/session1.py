"""Session 1 of the seed (§4): analysis of the aircraft model, q = 0.

One function per question, each returning a :class:`~flightdyn.studies.base.Study` whose numbers
come from the model functions (eqs. (24), (59), (71)–(80)), never typed in.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr
from scipy.optimize import brentq, minimize_scalar

from flightdyn.model.aerodynamics import drag_coefficient, lift_coefficient, pitch_moment_coefficient, stall_term, trim_dphr
from flightdyn.model.aircraft import Aircraft, configure
from flightdyn.model.aircraft import require_aircraft
from flightdyn.model.atmosphere import density
from flightdyn.core.constants import ALPHA0, C_M0, C_STALL, N_STALL, THRUST_DENSITY_EXPONENT
from flightdyn.studies.prose import in_languages, listed, texts, words
from flightdyn.model.propulsion import thrust
from flightdyn.studies.base import Study
from flightdyn.studies.results import LiftNumbers, MaxThrustNumbers, PitchMomentNumbers, PitchRateNumbers, TrimDeflectionNumbers, TrimmedLiftNumbers, TrimmedPolarNumbers
from flightdyn.plotting.session1 import (lift_chart, max_thrust_chart, pitch_moment_chart, pitch_rate_chart,
                                         trim_dphr_chart, trimmed_lift_chart, trimmed_polar_chart)

ALPHA_RANGE_DEG = (-10.0, 20.0)
STATIC_MARGINS_Q3 = (-0.1, 0.0, 0.2, 1.0)
STATIC_MARGINS_Q5 = (0.2, 1.0)
TAIL_VOLUME_SCALES = (0.5, 1.0, 1.5)
#: Speed used where the q-terms vanish (q = 0): C_L, C_D and C_m do not depend on it.
_ANY_SPEED = 200.0



def _labelled_values(loc, values, spec: str, name: str, labels, unit: str = "") -> str:
    """``0.123 (m_s = 0.2), …``: each value written by ``loc`` with ``spec``, its parameter's value beside it."""
    return loc.join(f"{loc.format(v, spec)} ({name} = {loc.format(x, 'g')}{unit})" for v, x in zip(values, labels))

def _cfg(ac: Aircraft, static_margin=0.2, tail_volume_scale=1.0):
    return configure(ac, static_margin=static_margin, mass_coeff=0.5, tail_volume_scale=tail_volume_scale)


def alpha_axis(n: int = 601) -> np.ndarray:
    """The angles of attack of the session-1 curves, rad (``n`` points over :data:`ALPHA_RANGE_DEG`)."""
    return np.deg2rad(np.linspace(*ALPHA_RANGE_DEG, n))


def stall_alpha(ac: Aircraft | str, *, static_margin: float = 0.2, trimmed: bool = False) -> float:
    """α (rad) where dC_L/dα = 0 (untrimmed, δ_PHR fixed) or dC_Le/dα = 0 (trimmed, C_m = 0).

    From eq. (59): C_stall (180/π)^N N |α − α0|^(N−1) = slope, slope = C_Lα, or the trimmed
    slope C_Lα + C_Lδ dδ_PHRe/dα = C_Lα − C_Lδ C_mα / C_mδ.
    """
    cfg = _cfg(require_aircraft(ac), static_margin)
    slope = float(cfg.cl_alpha - (cfg.cl_dphr * cfg.cm_alpha / cfg.cm_dphr if trimmed else 0.0))
    k = C_STALL * (180.0 / np.pi) ** N_STALL * N_STALL
    return ALPHA0 + (slope / k) ** (1.0 / (N_STALL - 1.0))


def q1_max_thrust(aircraft, *, altitudes=(3000.0, 10000.0), mach=None) -> Study:
    """Q1: maximum thrust F_max = F(δ_th = 1) vs Mach at two altitudes, eq. (24)."""
    ac = require_aircraft(aircraft)
    mach = np.linspace(0.4, 0.8, 41) if mach is None else np.asarray(mach, dtype=float)
    h = np.asarray(altitudes, dtype=float)
    fmax = thrust(density(h)[:, None], mach[None, :], 1.0, ac.max_thrust)
    data = xr.Dataset({"max_thrust": (("altitude", "mach"), fmax, {"units": "N", "long_name": "maximum thrust"})},
                      coords={"altitude": ("altitude", h, {"units": "m"}), "mach": mach})
    lo, hi = fmax[:, 0], fmax[:, -1]
    numbers = {
        "max_thrust_n": {f"{a:.0f}m": {f"M{mach[0]:.2f}": float(l), f"M{mach[-1]:.2f}": float(u)}
                         for a, l, u in zip(h, lo, hi)},
        "altitude_ratio": float(fmax[-1, 0] / fmax[0, 0]),
        "density_ratio_power": float((density(h[-1]) / density(h[0])) ** THRUST_DENSITY_EXPONENT),
        "mach_ratio": float(hi[0] / lo[0]),
        "f0_n": ac.max_thrust,
    }
    finding = texts("session1.q1_max_thrust.finding", h=h[0], h_2=h[-1], altitude_ratio=numbers['altitude_ratio'],
                    density_ratio_power=numbers['density_ratio_power'], mach=mach[0], mach_2=mach[-1],
                    mach_ratio=numbers['mach_ratio'], lo=lo[0] / 1e3, max_thrust_ac=ac.max_thrust / 1e3)
    table = pd.DataFrame(fmax / 1e3, index=[f"{a:.0f} m" for a in h], columns=[f"{m:.2f}" for m in mach]).iloc[:, ::10]

    return Study("s1q1", words("maximum_thrust_vs_mach"),
                 data, MaxThrustNumbers(**numbers), finding, max_thrust_chart, table.round(1), subject=ac.full_name)


#: How far from its linear law the lift may be and still be called linear (S1Q2: 1 %).
LINEAR_TOLERANCE = 0.01


def linear_lift_limit(ac: Aircraft, *, tolerance: float = LINEAR_TOLERANCE) -> float:
    """The angle of attack (rad) up to which C_L stays within ``tolerance`` of its linear law, at δ_PHR = 0, q = 0.

    The stall term of eq. (59), C_stall (180/π)^4.2 |α − α0|^4.2, is the only departure from the linear
    law C_L0 + C_Lα α: the root, above the zero lift, of stall(α) = tolerance × (C_L0 + C_Lα α). The stall
    term is |α − α0|^4.2: below α0 + 0.5° it is below 10⁻⁶, so the root is searched from there.
    """
    cfg = _cfg(ac)

    def linear(alpha):
        return float(lift_coefficient(alpha, 0.0, 0.0, _ANY_SPEED, cfg) + stall_term(alpha))

    top = stall_alpha(ac)
    # from half a degree above both the zero lift and α0 (where the stall term is nil), the departure only grows
    start = max(brentq(linear, ALPHA0 - 0.2, top), ALPHA0) + np.deg2rad(0.5)
    return float(brentq(lambda a: float(stall_term(a)) - tolerance * linear(a), start, top))


def q2_lift(aircraft, *, dphr_deg=(-30.0, 20.0)) -> Study:
    """Q2: C_L(α) for two PHR deflections, with the stall of eq. (59) located."""
    ac = require_aircraft(aircraft)
    cfg = _cfg(ac)
    alpha = alpha_axis()
    d = np.deg2rad(np.asarray(dphr_deg, dtype=float))
    cl = lift_coefficient(alpha[None, :], d[:, None], 0.0, _ANY_SPEED, cfg)
    a_stall = stall_alpha(ac)
    cl_max = lift_coefficient(a_stall, d, 0.0, _ANY_SPEED, cfg)
    data = xr.Dataset({"cl": (("dphr", "alpha"), cl, {"units": "1", "long_name": "lift coefficient"})},
                      coords={"dphr": ("dphr", d, {"units": "rad"}), "alpha": ("alpha", alpha, {"units": "rad"})})
    numbers = {"stall_alpha_rad": a_stall, "stall_alpha_deg": float(np.rad2deg(a_stall)),
               "cl_max": {f"{x:g}deg": float(c) for x, c in zip(dphr_deg, cl_max)},
               "cl_alpha_per_rad": float(cfg.cl_alpha), "cl_dphr_per_rad": float(cfg.cl_dphr),
               "linear_lift_alpha_deg": float(np.rad2deg(linear_lift_limit(ac))), "linear_tolerance": LINEAR_TOLERANCE}
    in_range = ALPHA_RANGE_DEG[0] <= numbers["stall_alpha_deg"] <= ALPHA_RANGE_DEG[1]
    cls = in_languages(_labelled_values, tuple(map(float, cl_max)), ".3f", "δ_PHR", tuple(map(float, dphr_deg)), "°")
    outside = "" if in_range else texts("session1.q2_lift.outside")
    finding = texts("session1.q2_lift.finding", stall_alpha_deg=numbers['stall_alpha_deg'], cls=cls,
                    linear_deg=numbers["linear_lift_alpha_deg"], tolerance=LINEAR_TOLERANCE,
                    cl_alpha_cfg=float(cfg.cl_alpha), cl_dphr_cfg=float(cfg.cl_dphr), outside=outside)
    table = pd.DataFrame({"δ_PHR (deg)": list(dphr_deg), "α_stall (deg)": numbers["stall_alpha_deg"],
                          "C_Lmax": [float(c) for c in cl_max]})

    return Study("s1q2", words("lift_coefficient_vs_angle_of_attack"),
                 data, LiftNumbers(**numbers), finding, lift_chart, table, subject=ac.full_name)


def q3_pitch_moment(aircraft, *, static_margins=STATIC_MARGINS_Q3) -> Study:
    """Q3: C_m(α) for several static margins at δ_PHR = 0, eq. (75), (77)."""
    ac = require_aircraft(aircraft)
    ms = np.asarray(static_margins, dtype=float)
    alpha = alpha_axis()
    cfg = _cfg(ac, ms[:, None])
    cm = pitch_moment_coefficient(alpha[None, :], 0.0, 0.0, _ANY_SPEED, cfg)
    slope = -ms * float(cfg.cl_w_alpha.ravel()[0]) + 0.0  # + 0.0: no "-0" at m_s = 0
    data = xr.Dataset({"cm": (("static_margin", "alpha"), cm, {"units": "1", "long_name": "pitch moment coefficient"})},
                      coords={"static_margin": ms, "alpha": ("alpha", alpha, {"units": "rad"})})
    numbers = {"cm_alpha_per_rad": {f"{m:g}": float(s) for m, s in zip(ms, slope)}, "cm0": C_M0}
    slopes = in_languages(_labelled_values, tuple(map(float, slope)), "+.3f", "m_s", tuple(map(float, ms)))
    finding = texts("session1.q3_pitch_moment.finding", slopes=slopes)
    table = pd.DataFrame({"m_s": ms, "C_mα (1/rad)": slope,
                          "stability": ["stable" if s < 0 else "neutral" if s == 0 else "unstable" for s in slope]})

    return Study("s1q3", words("pitch_moment_vs_angle_of_attack"),
                 data, PitchMomentNumbers(**numbers), finding, pitch_moment_chart, table, subject=ac.full_name)


def q4_trim_dphr(aircraft, *, static_margins=STATIC_MARGINS_Q3, tail_volume_scales=TAIL_VOLUME_SCALES) -> Study:
    """Q4: δ_PHRe(α) making C_m = 0 (q = 0), for several m_s and tail volumes V_t."""
    ac = require_aircraft(aircraft)
    ms = np.asarray(static_margins, dtype=float)
    vt = np.asarray(tail_volume_scales, dtype=float)
    alpha = alpha_axis()
    cfg = _cfg(ac, ms[None, :, None], vt[:, None, None])
    d = trim_dphr(alpha[None, None, :], 0.0, _ANY_SPEED, cfg)
    slope = -cfg.cm_alpha / cfg.cm_dphr + 0.0  # dδ_PHRe/dα
    data = xr.Dataset({"dphr": (("tail_volume_scale", "static_margin", "alpha"), d,
                                {"units": "rad", "long_name": "trim stabiliser deflection"})},
                      coords={"tail_volume_scale": vt, "static_margin": ms, "alpha": ("alpha", alpha, {"units": "rad"})})
    base = _cfg(ac)
    numbers = {"tail_volume": float(base.tail_volume),
               "slope": {f"Vt x{v:g}": {f"ms {m:g}": float(slope[i, j, 0]) for j, m in enumerate(ms)} for i, v in enumerate(vt)},
               "dphr_at_alpha0_deg": {f"Vt x{v:g}": float(np.rad2deg(d[i, 0, np.argmin(abs(alpha - ALPHA0))])) for i, v in enumerate(vt)}}
    i1 = int(np.argmin(abs(vt - 1.0)))
    sl = in_languages(_labelled_values, tuple(map(float, slope[i1, :, 0])), "+.3f", "m_s", tuple(map(float, ms)))
    finding = texts("session1.q4_trim_dphr.finding", sl=sl, tail_volume_base=float(base.tail_volume),
                    Vt_x1_dphr_at_alpha0_deg=numbers['dphr_at_alpha0_deg']['Vt x1'],
                    dphr_at_alpha0_deg_Vt_x_vt=numbers['dphr_at_alpha0_deg'][f'Vt x{vt[0]:g}'], vt=vt[0])
    table = pd.DataFrame(slope[:, :, 0], index=[f"dδ_PHRe/dα_e, V_t x {v:g}" for v in vt],
                         columns=[f"m_s = {m:g}" for m in ms])

    return Study("s1q4", words("trim_stabiliser_deflection_vs_trim"),
                 data, TrimDeflectionNumbers(**numbers), finding, trim_dphr_chart, table, subject=ac.full_name)


def trimmed_coefficients(ac: Aircraft, alpha, static_margin):
    """C_Le(α) and C_De(α) with δ_PHR = δ_PHRe(α) and q = 0 (session 1, Q5–Q6)."""
    cfg = _cfg(ac, static_margin)
    d = trim_dphr(alpha, 0.0, _ANY_SPEED, cfg)
    return lift_coefficient(alpha, d, 0.0, _ANY_SPEED, cfg), drag_coefficient(alpha, d, 0.0, _ANY_SPEED, cfg)


def q5_trimmed_lift(aircraft, *, static_margins=STATIC_MARGINS_Q5) -> Study:
    """Q5: trimmed lift C_Le(α_e) for two static margins."""
    ac = require_aircraft(aircraft)
    ms = np.asarray(static_margins, dtype=float)
    alpha = alpha_axis()
    cle, _ = trimmed_coefficients(ac, alpha[None, :], ms[:, None])
    cfg = _cfg(ac, ms)
    slope = cfg.cl_alpha - cfg.cl_dphr * cfg.cm_alpha / cfg.cm_dphr
    a_max = np.array([stall_alpha(ac, static_margin=m, trimmed=True) for m in ms])
    cle_max = np.array([float(trimmed_coefficients(ac, a, m)[0]) for a, m in zip(a_max, ms)])
    data = xr.Dataset({"cle": (("static_margin", "alpha"), cle, {"units": "1", "long_name": "trimmed lift coefficient"})},
                      coords={"static_margin": ms, "alpha": ("alpha", alpha, {"units": "rad"})})
    numbers = {"slope_per_rad": {f"{m:g}": float(s) for m, s in zip(ms, slope)},
               "cle_max": {f"{m:g}": float(c) for m, c in zip(ms, cle_max)},
               "alpha_cle_max_deg": {f"{m:g}": float(np.rad2deg(a)) for m, a in zip(ms, a_max)}}
    desc = listed("session1.q5_trimmed_lift.margin", [{"m": m, "s": s, "c": c, "a": np.rad2deg(a)}
                                                      for m, s, c, a in zip(ms, slope, cle_max, a_max)], sep="; ")
    finding = texts("session1.q5_trimmed_lift.finding", desc=desc)
    table = pd.DataFrame({"m_s": ms, "dC_Le/dα (1/rad)": slope, "C_Lemax": cle_max, "α_e at max (deg)": np.rad2deg(a_max)})

    return Study("s1q5", words("trimmed_lift_coefficient_vs_trim"),
                 data, TrimmedLiftNumbers(**numbers), finding, trimmed_lift_chart, table, subject=ac.full_name)


def max_lift_to_drag(ac: Aircraft | str, static_margin: float) -> tuple[float, float]:
    """Maximum of C_Le/C_De on the trimmed polar and the α_e where it occurs (rad).

    Bounded scalar maximisation (Brent) on [α0, α_stall,trimmed], from the polar of Q6.
    """
    ac = require_aircraft(ac)
    hi = stall_alpha(ac, static_margin=static_margin, trimmed=True)

    def neg_ld(a):
        cl, cd = trimmed_coefficients(ac, a, static_margin)
        return -float(cl / cd)

    res = minimize_scalar(neg_ld, bounds=(ALPHA0 + 1e-6, hi), method="bounded", options={"xatol": 1e-10})
    return -float(res.fun), float(res.x)


def q6_trimmed_polar(aircraft, *, static_margins=STATIC_MARGINS_Q5) -> Study:
    """Q6: trimmed polar C_Le(C_De) for two static margins, max L/D and its α_e."""
    ac = require_aircraft(aircraft)
    ms = np.asarray(static_margins, dtype=float)
    alpha = alpha_axis()
    cle, cde = trimmed_coefficients(ac, alpha[None, :], ms[:, None])
    best = [max_lift_to_drag(ac, m) for m in ms]
    cl_best = [float(trimmed_coefficients(ac, a, m)[0]) for (_, a), m in zip(best, ms)]
    # Dependence on m_s: drag difference at equal trimmed lift over the common lift range.
    cl_grid = np.linspace(0.1, min(cl_best) * 1.5, 50)
    front = [slice(0, int(np.argmax(cle[i])) + 1) for i in range(len(ms))]
    cd_at = np.array([np.interp(cl_grid, cle[i][front[i]], cde[i][front[i]]) for i in range(len(ms))])
    rel_spread = float(np.max(np.abs(cd_at[-1] - cd_at[0]) / cd_at[0]))
    data = xr.Dataset({"cle": (("static_margin", "alpha"), cle, {"units": "1"}),
                       "cde": (("static_margin", "alpha"), cde, {"units": "1"})},
                      coords={"static_margin": ms, "alpha": ("alpha", alpha, {"units": "rad"})})
    numbers = {"max_lift_to_drag": [{"static_margin": float(m), "value": v, "alpha_rad": a} for m, (v, a) in zip(ms, best)],
               "cl_at_max_ld": {f"{m:g}": c for m, c in zip(ms, cl_best)}, "drag_spread_at_equal_lift": rel_spread}
    desc = listed("session1.q6_trimmed_polar.margin", [{"m": m, "v": v, "a": np.rad2deg(a), "c": c}
                                                       for m, (v, a), c in zip(ms, best, cl_best)], sep="; ")
    ld = [v for v, _ in best]
    how = texts("session1.q6_trimmed_polar.strongly" if rel_spread > 0.10 else "session1.q6_trimmed_polar.little")
    finding = texts("session1.q6_trimmed_polar.finding", how=how, rel_spread=100 * rel_spread, ms=ms[0], ms_2=ms[-1],
                    desc=desc, ld_abs=abs(100 * (ld[-1] / ld[0] - 1)),
                    ld_change=texts("session1.q6_trimmed_polar.ld_falls" if ld[-1] < ld[0] else "session1.q6_trimmed_polar.ld_rises"))
    table = pd.DataFrame({"m_s": ms, "(L/D)max": [v for v, _ in best], "α_e (deg)": [np.rad2deg(a) for _, a in best],
                          "C_Le": cl_best})

    return Study("s1q6", words("trimmed_polar_and_maximum_lift_to"),
                 data, TrimmedPolarNumbers(**numbers), finding, trimmed_polar_chart, table, subject=ac.full_name)


def q7_why_q_zero(aircraft, *, point: dict | None = None) -> Study:
    """Why session 1 may take q = 0 (the seed asks to justify it afterwards): the size of the C_Lq q and
    C_mq q terms at a trimmed point, for the pitch rates of the session-3 wind-shear response."""
    from flightdyn.simulation.trajectory import wind_shear
    from flightdyn.analysis.trim import trim
    from flightdyn.studies.points import PREFERRED_POINT

    ac = require_aircraft(aircraft)
    point = dict(point or PREFERRED_POINT)
    tr = trim(ac, **point)
    cfg = tr.configuration
    run = wind_shear(tr, duration=240.0, dt=0.05)
    q = run["q"].values
    i = int(np.argmax(np.abs(q)))
    q_peak, t_peak = float(q[i]), float(run.time[i])
    alpha_dev = float(np.max(np.abs(run["alpha"].values - tr.alpha)))
    a, d, v = float(tr.alpha), float(tr.dphr), float(tr.va)
    cl0 = float(lift_coefficient(a, d, 0.0, v, cfg))
    dcl_q = float(lift_coefficient(a, d, q_peak, v, cfg)) - cl0
    dcm_q = float(pitch_moment_coefficient(a, d, q_peak, v, cfg) - pitch_moment_coefficient(a, d, 0.0, v, cfg))
    dcm_alpha = float(abs(cfg.cm_alpha) * alpha_dev)
    late = run.time > 30.0
    q_late = float(np.max(np.abs(q[late])))
    numbers = {"point": point, "q_peak_radps": q_peak, "t_peak_s": t_peak, "cl_trim": cl0, "dcl_q": dcl_q,
               "dcm_q": dcm_q, "dcm_alpha": dcm_alpha, "q_after_30s_radps": q_late}
    p = point
    finding = texts("session1.q7_why_q_zero.finding", p_altitude=p['altitude'], p_mach=p['mach'],
                    p_static_margin=p['static_margin'], p_mass_coeff=p['mass_coeff'], q_peak=np.rad2deg(q_peak),
                    t_peak=t_peak, dcl_q=dcl_q, cl0_dcl_q=100 * abs(dcl_q) / cl0, cl0=cl0, dcm_q=dcm_q,
                    dcm_alpha=dcm_alpha, q_late=np.rad2deg(q_late))
    table = pd.DataFrame({"term": ["C_L trim", "C_Lq q (peak q)", "C_mq q (peak q)", "|C_mα Δα| (peak |Δα|)"],
                          "value": [cl0, dcl_q, dcm_q, dcm_alpha]})

    return Study("s1q7", words("why_q_0_in_session_1"),
                 run.data, PitchRateNumbers(**numbers), finding, pitch_rate_chart, table, subject=ac.full_name)


def session1(aircraft) -> list[Study]:
    """All six questions of session 1, and the justification of q = 0 the seed asks for."""
    return [q1_max_thrust(aircraft), q2_lift(aircraft), q3_pitch_moment(aircraft), q4_trim_dphr(aircraft),
            q5_trimmed_lift(aircraft), q6_trimmed_polar(aircraft), q7_why_q_zero(aircraft)]
