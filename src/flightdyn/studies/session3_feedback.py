"""Session 3, Q5 as an expert does it: handling on both linear models (SPEC decision 14), the
feedback at a point that fails Level 1, and its robustness over the grid (one gain, then a gain
schedule), with the stabiliser's travel and rate limits in the non-linear check."""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from flightdyn.qualities.handling import check_category
from flightdyn.core.status import DEFAULT_CATEGORY, Status
from flightdyn.model.registry import get_aircraft
from flightdyn.qualities.control_design import design_phr_feedback
from flightdyn.i18n import pick, text
from flightdyn.analysis.linear import linearize
from flightdyn.qualities.phr_limits import A320_THS_LIMITS, A320_THS_RATE_ONLY, simulate_phr_limited
from flightdyn.qualities.robustness import closed_loop_eigenvalues, gain_schedule, grid_levels, level_counts
from flightdyn.simulation.trajectory import wind_shear, wind_shear_deviation
from flightdyn.analysis.trim import trim
from flightdyn.studies.base import Study
from flightdyn.plotting.style import COLORS, axes

W_H = 2.0  # m/s, SPEC decision 7
#: The failing point of issue 13: ζ_sp ≈ 0.185 on the A320, worse than Level 1 in category B.
FAILING_POINT = {"altitude": 10000.0, "mach": 0.6, "static_margin": 1.0, "mass_coeff": 1.0}
#: Phugoid damping aimed at by the designs of this module (as the demonstration of session 3).
PH_ZETA_MIN = 0.5
#: Nodes of the gain schedule (a subset of the seed grid: the other grid points use interpolated gains).
SCHEDULE_ALTITUDES = (3000.0, 6000.0, 8000.0, 10000.0)
SCHEDULE_MACHS = (0.4, 0.6, 0.8)
LEVEL_NAMES = ("level_1", "level_2", "level_3", "worse")


def _counts_line(c: dict, lang: str) -> str:
    return pick(f"{c['level_1']} Level 1, {c['level_2']} Level 2, {c['level_3']} Level 3, {c['worse']} worse than Level 3",
                f"{c['level_1']} niveau 1, {c['level_2']} niveau 2, {c['level_3']} niveau 3, {c['worse']} pire que le niveau 3",
                lang)


def both_models(ds, *, category: str = DEFAULT_CATEGORY, ph_zeta_min: float = PH_ZETA_MIN) -> dict:
    """Open-loop levels on A4 and on the 5-state model, and a per-point design wherever either fails.

    The design at each failing point is :func:`~flightdyn.qualities.control_design.design_phr_feedback`
    (pole placement on A4, phugoid damping at least ``ph_zeta_min``); its gain is then flown on
    both models (A5 − b5 [0, K]).
    """
    one = ds.squeeze("aircraft") if "aircraft" in ds.dims else ds
    ok = one.status.values == Status.OK
    l4, l5 = grid_levels(one, model="a4", category=category), grid_levels(one, model="a5", category=category)
    fail = ok & ((np.asarray(l4.overall) > 1) | (np.asarray(l5.overall) > 1))
    gains = np.full(ok.shape + (4,), np.nan)
    ac = get_aircraft(str(np.atleast_1d(ds["aircraft"].values)[0]))
    for index in zip(*np.nonzero(fail)):
        point = {d: float(one[d].values[i]) for d, i in zip(one.status.dims, index)}
        gains[index] = design_phr_feedback(trim(ac, **point), category=category, ph_zeta_min=ph_zeta_min).K
    c4, c5 = grid_levels(one, model="a4", gains=gains, category=category), grid_levels(one, model="a5", gains=gains,
                                                                                        category=category)
    crit = {m: {name: level_counts(lv, ok, name) for name in ("overall", "phugoid", "sp_damping", "sp_frequency")}
            for m, lv in (("a4", l4), ("a5", l5))}
    closed = {m: level_counts(lv, fail) for m, lv in (("a4", c4), ("a5", c5))}
    return {"ok": ok, "levels_a4": l4, "levels_a5": l5, "fail": fail, "gains": gains, "closed_a4": c4, "closed_a5": c5,
            "criteria": crit, "closed_counts": closed, "dims": one.status.dims, "grid": one}


def point_levels(tr, lin, k, category: str = DEFAULT_CATEGORY) -> dict:
    """Overall levels at one trim, open and closed loop with gain ``k``, on A4 and on the 5-state model."""
    ds = xr.Dataset({"A": (("row", "col"), lin.A), "B": (("row", "input"), lin.B), "status": ((), tr.status),
                     "va": ((), tr.va), "mass": ((), float(tr.configuration.mass)), "altitude": ((), float(tr.state[1]))},
                    coords={"aircraft": tr.aircraft.name})
    return {m: {"open": int(np.asarray(grid_levels(ds, model=m, category=category).overall)),
                "closed": int(np.asarray(grid_levels(ds, model=m, gains=k, category=category).overall))}
            for m in ("a4", "a5")}


def _response_panels(fig, ax, runs, labels, styles, lang, title):
    grid = axes(fig, 2, 2, ax=ax, sharex=True) if ax is None else axes(fig, 2, 2, ax=ax)
    panels = (("V_a", 1.0, "va_mps"), ("alpha", 180 / np.pi, "alpha_deg"), ("theta", 180 / np.pi, "theta_deg"),
              ("dphr", 180 / np.pi, "dphr_deg"))
    for i, (name, scale, label) in enumerate(panels):
        a = grid[i // 2, i % 2]
        for j, ((t, y), lab) in enumerate(zip(runs, labels)):
            a.plot(t, y[name] * scale, ls=styles[j], color=COLORS[j], label=lab)
        a.set_ylabel(text(label, lang))
        a.ticklabel_format(axis="y", useOffset=False)
        if i // 2 == 1:
            a.set_xlabel(text("time_s", lang))
    grid[0, 0].legend(fontsize=11, loc="upper right")
    fig.suptitle(title)


def _series(run):
    return run.time, {k: run[k].values for k in ("V_a", "alpha", "theta", "dphr")}


def _limited_series(run, k=0):
    s = run.states[:, k]
    return run.time, {"V_a": s[:, 2], "alpha": s[:, 3], "theta": s[:, 4], "dphr": run.dphr[:, k]}


def q5_failing_point(aircraft, *, point: dict | None = None, category: str = DEFAULT_CATEGORY) -> Study:
    """The PHR feedback where it is needed: a point that fails Level 1 open loop (issue 13, item 17)."""
    category = check_category(category)  # a plain "A", "B" or "C" for the files' attributes
    ac = get_aircraft(aircraft)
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
               "summary": summary}
    kstr = ", ".join(f"{v:.4g}" for v in k)
    p = point
    poles4 = ", ".join(f"{e.real:.4f} {e.imag:+.4f}j" for e in e4 if e.imag >= 0)
    rate_deg = np.rad2deg(A320_THS_LIMITS.rate_max)
    en = (f"At {p['altitude']:.0f} m, M {p['mach']:g}, m_s {p['static_margin']:g}, k_m {p['mass_coeff']:g} the open loop has "
          f"ζ_sp = {float(sp_open.sp_zeta):.3f}: Level {lvl['a4']['open']} on A4 and {lvl['a5']['open']} on the 5-state model "
          f"(worse than Level 1: ζ_sp < 0.30). The gain K = [{kstr}] (k_Va rad s/m, k_α, k_θ, k_q rad s) places the poles of "
          f"A4 − b K at {poles4} (and conjugates): Level {lvl['a4']['closed']} on A4; the same law on the 5-state model "
          f"(no gain on h_G) is Level {lvl['a5']['closed']}. On the non-linear model the wind-shear response of θ keeps "
          f"{100 * decay['open']:.0f}% of its peak after 240 s open loop and {100 * decay['closed']:.2f}% closed loop, with at "
          f"most {numbers['dphr_peak_deg']:.2f}° of PHR. The trim needs δ_PHRe = {numbers['trim_dphr_deg']:.1f}°, "
          + (f"outside the A320 stabiliser's travel [−13.5°, +4°]: with the seed's model (no elevator) the PHR carries the "
             f"whole trim. With the travel lifted and the rate limited to {rate_deg:.1f}°/s, "
             if outside else f"inside the A320 stabiliser's travel; with its travel and a rate of {rate_deg:.1f}°/s, ")
          + f"the servo is rate-limited for {limited.time_at_rate_limit[0]:.1f} s and θ keeps {100 * decay['limited']:.2f}% "
          f"of its peak after 240 s.")
    fr = (f"À {p['altitude']:.0f} m, M {p['mach']:g}, m_s {p['static_margin']:g}, k_m {p['mass_coeff']:g} la boucle ouverte a "
          f"ζ_sp = {float(sp_open.sp_zeta):.3f} : niveau {lvl['a4']['open']} sur A4 et {lvl['a5']['open']} sur le modèle à "
          f"5 états (moins bon que le niveau 1 : ζ_sp < 0,30). Le gain K = [{kstr}] (k_Va rad s/m, k_α, k_θ, k_q rad s) place "
          f"les pôles de A4 − b K en {poles4} (et leurs conjugués) : niveau {lvl['a4']['closed']} sur A4 ; la même loi sur le "
          f"modèle à 5 états (sans gain sur h_G) est de niveau {lvl['a5']['closed']}. Sur le modèle non linéaire, la réponse "
          f"de θ au cisaillement garde {100 * decay['open']:.0f} % de son maximum après 240 s en boucle ouverte et "
          f"{100 * decay['closed']:.2f} % en boucle fermée, avec au plus {numbers['dphr_peak_deg']:.2f}° de PHR. Le trim "
          f"demande δ_PHRe = {numbers['trim_dphr_deg']:.1f}°, "
          + (f"hors du débattement du plan horizontal de l'A320 [−13,5° ; +4°] : dans le modèle du document (sans gouverne "
             f"de profondeur) le PHR porte tout l'équilibrage. Débattement levé et vitesse limitée à {rate_deg:.1f}°/s, "
             if outside else f"dans le débattement du plan horizontal de l'A320 ; avec ce débattement et {rate_deg:.1f}°/s, ")
          + f"le servo est en butée de vitesse pendant {limited.time_at_rate_limit[0]:.1f} s et θ garde "
          f"{100 * decay['limited']:.2f} % de son maximum après 240 s.")
    table = pd.DataFrame({
        "model": ["A4", "A5 (h_G)"],
        "open-loop level": [lvl["a4"]["open"], lvl["a5"]["open"]],
        "closed-loop level": [lvl["a4"]["closed"], lvl["a5"]["closed"]],
        "closed-loop eigenvalues": ["; ".join(f"{e.real:.4f} {e.imag:+.4f}j" for e in e) for e in (e4, e5)],
    })
    data = xr.concat([open_nl.data, closed_nl.data], dim=xr.DataArray(["open loop", "closed loop"], dims="model"))

    def plot(study, fig, lang, ax=None):
        runs = (_series(open_nl), _series(closed_nl), _limited_series(limited))
        labels = (pick("open loop", "boucle ouverte", lang), pick("closed loop", "boucle fermée", lang),
                  pick(f"closed loop, PHR rate ≤ {rate_deg:.1f}°/s", f"boucle fermée, vitesse PHR ≤ {rate_deg:.1f}°/s", lang))
        _response_panels(fig, ax, runs, labels, ("-", "-", "--"), lang,
                         f"{ac.full_name} — {study.heading(lang)}\n"
                         f"{p['altitude']:.0f} m, M {p['mach']:g}, m_s {p['static_margin']:g}, k_m {p['mass_coeff']:g} ; "
                         f"K = [{kstr}]")

    return Study("s3q5c", {"en": "PHR feedback at a point that fails Level 1",
                           "fr": "Retour d'état sur le PHR en un point qui n'est pas de niveau 1"},
                 data, numbers, {"en": en, "fr": fr}, plot, table)


def q6_robustness(aircraft, *, point: dict, category: str = DEFAULT_CATEGORY) -> Study:
    """One gain flown over the whole grid, then a gain schedule over altitude and Mach (issue 13, item 18)."""
    category = check_category(category)  # a plain "A", "B" or "C" for the files' attributes
    from flightdyn.analysis.grid import trim_grid

    ac = get_aircraft(aircraft)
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
    levels = {c: {mdl: grid_levels(ds, model=mdl, gains=g, category=category) for mdl in ("a4", "a5")}
              for c, g in cases.items()}
    both_l1 = {c: ok & (np.asarray(v["a4"].overall) == 1) & (np.asarray(v["a5"].overall) == 1) for c, v in levels.items()}
    counts = {c: {mdl: level_counts(lv, ok) for mdl, lv in v.items()} for c, v in levels.items()}
    # Non-linear check with the stabiliser's limits: every ok point, both gain sets, one batch.
    from flightdyn.simulation.trims import concat_trims

    flat = trim(ac, altitude=h[ok], mach=m[ok], static_margin=ds.static_margin.broadcast_like(ds.status)
                .transpose(*dims).values[ok], mass_coeff=ds.mass_coeff.broadcast_like(ds.status).transpose(*dims).values[ok])
    both = concat_trims(flat, flat)
    gains = np.concatenate([cases["single"][ok], cases["schedule"][ok]])
    run = simulate_phr_limited(both, feedback=gains, initial_deviation=wind_shear_deviation(both, w_h=W_H),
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
               "limits": A320_THS_LIMITS.describe("en"), "summary": summary}
    data = xr.Dataset({f"level_{c}_{mdl}": (dims, np.asarray(lv.overall)) for c, v in levels.items() for mdl, lv in v.items()},
                      coords={d: ds[d].values for d in dims})
    data["scheduled_K"] = (dims + ("gain",), k_sched)
    outside = np.zeros(ok.shape, dtype=bool)
    outside[ok] = run.trim_outside_travel[:n_ok]
    data["trim_outside_phr_travel"] = (dims, outside)
    s1, s2 = sat["single"], sat["schedule"]
    ks = ", ".join(f"{v:.4g}" for v in k_single)
    lim_en, lim_fr = A320_THS_LIMITS.describe("en"), A320_THS_LIMITS.describe("fr")
    en = (f"One gain, K = [{ks}], designed at {point['altitude']:.0f} m, M {point['mach']:g}, m_s {point['static_margin']:g}, "
          f"k_m {point['mass_coeff']:g}, flown over the {n_ok} ok points: A4 {_counts_line(counts['single']['a4'], 'en')}; "
          f"5-state model {_counts_line(counts['single']['a5'], 'en')}; Level 1 on both at {both_l1['single'].sum()} points. "
          f"A gain schedule designed at the nominal loading on the nodes {', '.join(f'{a:.0f}' for a in SCHEDULE_ALTITUDES)} m "
          f"× M {', '.join(f'{x:g}' for x in SCHEDULE_MACHS)} ({sched.filled.sum()} node(s) without an equilibrium take the "
          f"gains of the nearest node) and interpolated bilinearly elsewhere: A4 {_counts_line(counts['schedule']['a4'], 'en')}; "
          f"5-state model {_counts_line(counts['schedule']['a5'], 'en')}; Level 1 on both at {both_l1['schedule'].sum()} points. "
          f"Non-linear check over 120 s with the stabiliser's limits ({lim_en}): {s1['trim_outside_travel']} of the {n_ok} "
          f"trims already need more nose-up PHR than the travel allows (the seed's PHR carries the whole trim, without "
          f"elevator); of the {s1['flown']} others, the single gain saturates the travel at {s1['travel_saturated']} and the "
          f"rate at {s1['rate_saturated']} points, the schedule at {s2['travel_saturated']} and {s2['rate_saturated']}. The "
          f"rate limit is reached at the first instant, because the gust's jump of α asks for an instant step of PHR; it "
          f"lasts {s1['median_time_at_rate_limit_s']:.1f} s at the median point (at most {s1['max_time_at_rate_limit_s']:.1f} s) "
          f"with the single gain. {s1['settled']} and {s2['settled']} of the {s1['flown']} runs are back within 20% of their "
          f"peak deviation after 120 s; the largest remaining deviation is {100 * s1['largest_remaining']:.0f}% of its peak "
          f"(single gain) and {100 * s2['largest_remaining']:.0f}% (schedule), and {s1['left_domain']} + {s2['left_domain']} "
          f"runs left the model's domain.")
    fr = (f"Un seul gain, K = [{ks}], calculé à {point['altitude']:.0f} m, M {point['mach']:g}, m_s {point['static_margin']:g}, "
          f"k_m {point['mass_coeff']:g}, appliqué aux {n_ok} points ok : A4 {_counts_line(counts['single']['a4'], 'fr')} ; "
          f"modèle à 5 états {_counts_line(counts['single']['a5'], 'fr')} ; niveau 1 sur les deux modèles en "
          f"{both_l1['single'].sum()} points. Une table de gains calculée à la configuration nominale aux nœuds "
          f"{', '.join(f'{a:.0f}' for a in SCHEDULE_ALTITUDES)} m × M {', '.join(f'{x:g}' for x in SCHEDULE_MACHS)} "
          f"({sched.filled.sum()} nœud(s) sans équilibre prennent les gains du nœud le plus proche) et interpolée "
          f"linéairement ailleurs : A4 {_counts_line(counts['schedule']['a4'], 'fr')} ; modèle à 5 états "
          f"{_counts_line(counts['schedule']['a5'], 'fr')} ; niveau 1 sur les deux modèles en {both_l1['schedule'].sum()} "
          f"points. Vérification non linéaire sur 120 s avec les limites du plan horizontal ({lim_fr}) : "
          f"{s1['trim_outside_travel']} des {n_ok} trims demandent déjà plus de PHR à cabrer que le débattement (le PHR du "
          f"document porte tout l'équilibrage, sans gouverne de profondeur) ; sur les {s1['flown']} autres, le gain unique "
          f"atteint la butée de débattement en {s1['travel_saturated']} points et de vitesse en {s1['rate_saturated']}, la "
          f"table de gains en {s2['travel_saturated']} et {s2['rate_saturated']}. La butée de vitesse est atteinte dès le "
          f"premier instant, car le saut de α dû à la rafale demande un échelon instantané de PHR ; elle dure "
          f"{s1['median_time_at_rate_limit_s']:.1f} s au point médian (au plus {s1['max_time_at_rate_limit_s']:.1f} s) avec le "
          f"gain unique. {s1['settled']} et {s2['settled']} des {s1['flown']} vols sont revenus à moins de 20 % de leur écart "
          f"maximal après 120 s ; le plus grand écart restant vaut {100 * s1['largest_remaining']:.0f} % de son maximum (gain "
          f"unique) et {100 * s2['largest_remaining']:.0f} % (table de gains), et {s1['left_domain']} + {s2['left_domain']} vols "
          f"sont sortis du domaine du modèle.")
    rows = []
    for c in cases:
        for mdl in ("a4", "a5"):
            rows.append({"gain": c, "model": mdl.upper(), **counts[c][mdl]})
    table = pd.DataFrame(rows)

    def plot(study, fig, lang, ax=None):
        from matplotlib.colors import BoundaryNorm, ListedColormap
        from matplotlib.lines import Line2D
        from matplotlib.patches import Patch

        from flightdyn.analysis.grid import SEED_MASS_COEFFS, SEED_STATIC_MARGINS

        combos = [(ms, km) for ms in SEED_STATIC_MARGINS for km in SEED_MASS_COEFFS]
        grid = axes(fig, 2, len(combos), ax=ax, sharex=True, sharey=True) if ax is None else axes(fig, 2, len(combos), ax=ax)
        from flightdyn.core.palette import LEVEL_COLOURS

        cmap = ListedColormap([LEVEL_COLOURS[k] for k in range(5)])
        norm = BoundaryNorm(np.arange(-0.5, 5.5), cmap.N)
        x, y = ds.mach.values, ds.altitude.values
        for r, c in enumerate(cases):
            for j, (ms, km) in enumerate(combos):
                a = grid[r, j]
                l5 = study.data[f"level_{c}_a5"].sel(static_margin=ms, mass_coeff=km).transpose("altitude", "mach").values
                l4 = study.data[f"level_{c}_a4"].sel(static_margin=ms, mass_coeff=km).transpose("altitude", "mach").values
                st = ds.status.sel(static_margin=ms, mass_coeff=km).transpose("altitude", "mach").values
                show = np.where(st == Status.OK, l5, 0)
                a.pcolormesh(x, y, show, cmap=cmap, norm=norm, shading="nearest")
                beyond = study.data["trim_outside_phr_travel"].sel(static_margin=ms, mass_coeff=km).transpose(
                    "altitude", "mach").values
                jj, ii = np.meshgrid(x, y)
                a.plot(jj[beyond], ii[beyond], "x", color="0.15", ms=6, mew=1.5)
                for ii, alt in enumerate(y):
                    for jj, mach in enumerate(x):
                        if st[ii, jj] == Status.OK and l4[ii, jj] != l5[ii, jj]:
                            a.text(mach, alt, f"A4 : {l4[ii, jj]}" if lang == "fr" else f"A4: {l4[ii, jj]}",
                                   ha="center", va="center", fontsize=8)
                a.grid(False)
                if r == 0:
                    a.set_title(f"m_s = {ms:g}, k_m = {km:g}", fontsize=12)
                if r == 1:
                    a.set_xlabel(text("mach", lang), fontsize=12)
                if j == 0:
                    a.set_ylabel((pick("one gain", "gain unique", lang) if c == "single" else
                                  pick("gain schedule", "table de gains", lang)) + "\n" + text("altitude_m", lang), fontsize=12)
                a.tick_params(labelsize=10)
        handles = [Patch(color=cmap(1), label=pick("Level 1", "niveau 1", lang)),
                   Patch(color=cmap(2), label=pick("Level 2", "niveau 2", lang)),
                   Patch(color=cmap(3), label=pick("Level 3", "niveau 3", lang)),
                   Patch(color=cmap(0), label=pick("not ok (no trim or δ_th > 1)", "pas ok (sans trim ou δ_th > 1)", lang)),
                   Line2D([], [], ls="", marker="x", color="0.15", mew=1.5,
                          label=pick("trim δ_PHRe beyond the A320 THS travel", "δ_PHRe de trim hors débattement du PHR de l'A320", lang))]
        fig.legend(handles=handles, loc="outside lower center", ncol=5, fontsize=10)
        fig.suptitle(f"{ac.full_name} — {study.heading(lang)}\n"
                     + pick("closed-loop level on the 5-state model (A4's level written where it differs)",
                            "niveau en boucle fermée sur le modèle à 5 états (niveau A4 indiqué s'il diffère)", lang))

    return Study("s3q6", {"en": "Robustness of the PHR feedback over the grid: one gain, then a gain schedule",
                          "fr": "Robustesse du retour d'état sur la grille : un gain, puis une table de gains"},
                 data, numbers, {"en": en, "fr": fr}, plot, table)
