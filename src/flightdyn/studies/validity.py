"""The report's section "How real is the model?" (« Le modèle face aux avions réels »).

Built from one :func:`flightdyn.validation.validate` document: the real limits over the model's
envelope, drag and thrust against OpenAP, the modes against JSBSim, the textbook approximations.
Every finding is written from the numbers, in English and in French.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from flightdyn.model.aircraft import require_aircraft
from flightdyn.studies.base import Study
from flightdyn.studies.results import ApproximationsNumbers, JsbsimPolesNumbers, MissingDataNumbers, OpenapNumbers, RealLimitsNumbers
from flightdyn.studies.prose import in_languages, listed, texts, translated, words
from flightdyn.plotting.validity import approximations_chart, drag_chart, jsbsim_poles_chart, real_limits_chart



def _sentences(loc, items) -> str:
    """The texts ``items`` in ``loc``'s language, each capitalised, one after the other."""
    return " ".join(text[:1].upper() + text[1:] for text in (item[loc.lang] for item in items))


def shortening_phrase(drops_pct):
    """« by 12% » / « by 11–13% »: the range of the phugoid's shortening (in %), one value when the range rounds to one."""
    lo, hi = min(drops_pct), max(drops_pct)
    if round(lo) == round(hi):
        return texts("validity.modes.drop_one", drop=lo / 100)
    return texts("validity.modes.drop_range", drop_lo=lo, drop_hi=hi / 100)

def status_map(ac) -> dict:
    """What v1 draws: the trim statuses over 0–11 000 m x M 0.25–0.9 (m_s 0.2, k_m 0.5) as the map's status
    codes, the real speed boundary per altitude, the seed grid's points and whether each is inside the real
    envelope, and the real limits named in the legend and the title."""
    from flightdyn.envelope import STATUS_CODES
    from flightdyn.analysis.grid import SEED_ALTITUDES, SEED_MACHS
    from flightdyn.model.limits import inside_envelope, max_operating_mach, real_limits
    from flightdyn.analysis.trim import trim

    alt = np.linspace(0.0, 11000.0, 45)
    mach = np.round(np.linspace(0.25, 0.9, 53), 4)
    tr = trim(ac, altitude=alt[:, None], mach=mach[None, :], static_margin=0.2, mass_coeff=0.5)
    hh, mm = np.meshgrid(SEED_ALTITUDES, SEED_MACHS, indexing="ij")
    lim = real_limits(ac)
    return {"altitude_m": alt, "mach": mach, "status_code": np.vectorize(STATUS_CODES.get)(np.asarray(tr.status)),
            "real_max_mach": max_operating_mach(ac, alt), "seed_altitude_m": hh, "seed_mach": mm,
            "seed_inside": inside_envelope(ac, hh, mm).inside, "vmo_kt": lim.vmo_kt, "mmo": lim.mmo,
            "ceiling_m": lim.ceiling}


def limits_study(ac, doc) -> Study:
    """v1: the real limits, and the seed-grid points outside them."""
    lim, g = doc["limits"], doc["grid"]
    by = g["by_reason"]
    reasons = listed("validity.limits.reason", [{"count": v, "reason": translated(k)}
                                                for k, v in by.items()], empty="validity.limits.no_reason")
    finding = texts("validity.limits.finding", name=ac.name, vmo_kt=lim["vmo_kt"], ceiling_m=lim["ceiling_m"],
                    openap_type=lim["openap_type"], outside=g["outside"], points=g["points"], reasons=reasons,
                    **dict(mmo=lim["mmo"], n_limit=lim["load_factor_limit"],
                              max_bank_deg=np.rad2deg(np.arccos(1 / lim["load_factor_limit"]))))
    table = pd.DataFrame({"limit": ["mmo", "vmo_kt", "ceiling_m", "mtow_kg", "oew_kg", "load_factor_limit"],
                          "value": [lim["mmo"], lim["vmo_kt"], lim["ceiling_m"], lim["mtow_kg"], lim["oew_kg"],
                                    lim["load_factor_limit"]],
                          "source": [lim["source"][k] for k in ("mmo", "vmo_kt", "ceiling_m", "mtow_kg", "oew_kg",
                                                                "load_factor_limit")]})

    return Study("v1", words("the_real_limits_over_the_model_s"),
                 table, RealLimitsNumbers(grid=g, limits={k: v for k, v in lim.items() if k != "source"}, map=status_map(ac)),
                 finding, real_limits_chart, table, subject=ac.name)


def drag_study(ac, doc) -> Study:
    """v2: drag, thrust and L/D against OpenAP."""
    from flightdyn.validation import headline
    from flightdyn.validation.openap_compare import drag_curves

    oa = doc["openap"]
    r, ld, pol = oa["ratios"], oa["ld_max"], oa["polar"]
    curves = drag_curves(ac)
    synonym = (doc["limits"] or {}).get("note")
    note = texts("validity.drag.note", openap_aircraft=oa["aircraft"], note=synonym, name=ac.name) if synonym else ""
    d, t = r["drag_ratio"], r["thrust_ratio_cruise"]
    frame = pd.DataFrame(oa["points"])
    by_alt = frame.groupby("altitude_m")["thrust_ratio_cruise"].median()
    t_lo, t_hi = float(by_alt.iloc[0]), float(by_alt.iloc[-1])
    with_mach = [np.sign(g.sort_values("mach")["thrust_ratio_cruise"].iloc[[0, -1]].diff().iloc[-1])
                 for _, g in frame.groupby("altitude_m") if g["mach"].nunique() > 1]
    mach_trend = {1.0: "grows", -1.0: "falls"}.get(with_mach[0], "mixed") if len(set(with_mach)) == 1 else "mixed"
    cd0x, kx = pol["seed_cd0"] / pol["openap_cd0"], pol["seed_k"] / pol["openap_k"]
    finding = texts("validity.drag.finding", points=len(oa["points"]), openap_note=note,
                    climb_roc_ftmin=oa["climb_roc_ftmin"], engine=oa["engine"]["name"],
                    f0_openap_kn=oa["engine"]["static_thrust_n"] / 1e3, f0_seed_kn=ac.max_thrust / 1e3,
                    f0_ratio=oa["engine"]["static_thrust_ratio"],
                    trend=texts("validity.drag.grows" if t_hi > t_lo else "validity.drag.falls"),
                    altitude_pace=texts("validity.drag.more_slowly" if t_hi > t_lo else "validity.drag.faster"),
                    mach_cause=(texts("validity.drag.mach_grows") if mach_trend == "grows" else
                                texts("validity.drag.mach_falls") if mach_trend == "falls" else ""),
                    **dict(static_margin=oa["static_margin"], mass_coeff=oa["mass_coeff"], drag_median=d["median"],
                              drag_min=d["min"], drag_max=d["max"], thrust_median=t["median"],
                              climb_median=r["thrust_ratio_climb"]["median"], ld_seed=ld["seed"], cl_seed=ld["cl_seed"],
                              ld_openap=ld["openap"], cl_openap=ld["cl_openap"], seed_cd0=pol["seed_cd0"],
                              seed_k=pol["seed_k"], openap_cd0=pol["openap_cd0"], openap_k=pol["openap_k"],
                              cd0_ratio=cd0x, k_ratio=kx, thrust_low=t_lo, thrust_high=t_hi))
    table = pd.DataFrame(oa["points"])[["altitude_m", "mach", "mass_kg", "drag_seed_n", "drag_openap_n", "drag_ratio",
                                        "thrust_ratio_cruise", "thrust_ratio_climb"]]

    return Study("v2", words("drag_thrust_and_l_d_against_openap"),
                 table, OpenapNumbers(ratios=r, ld_max=ld, polar=pol, engine=oa["engine"], summary={"validity": headline(doc)}, curves=curves),
                 finding, drag_chart, table.round(3), subject=ac.name)


def _phugoid_shortenings(points) -> list[float]:
    """How much keeping the altitude as a state shortens the phugoid's period, in % of the 4-state one, for
    both models at every point of a JSBSim comparison."""
    return [100 * (1 - m["ph5_period_s"] / m["ph_period_s"]) for p in points for m in (p["seed"], p["jsbsim"])
            if m.get("ph5_period_s")]


def _mechanisms(ac, js, reference):
    """The sentence on the model's mechanisms: from the aircraft's own JSBSim comparison when its margin is an
    airliner's, else from ``reference`` (``validate``'s ``jsbsim_reference``), the own one then a check only."""
    if reference is None:
        return texts("validity.modes.mechanisms_own", drops=shortening_phrase(_phugoid_shortenings(js["points"])))
    first, matched = reference["points"][0], reference["points"][1]
    return texts("validity.modes.mechanisms_reference", name=ac.name, model=js["model"],
                 js_static_margin=js["points"][0]["jsbsim_static_margin"], ref_model=reference["model"],
                 ref_name=reference["aircraft"], ref_static_margin=first["jsbsim_static_margin"],
                 ref_altitude_m=first["altitude_m"], ref_seed_sp_wn=first["seed"]["sp_wn_radps"],
                 ref_matched_sp_wn=matched["seed"]["sp_wn_radps"], ref_js_sp_wn=first["jsbsim"]["sp_wn_radps"],
                 drops=shortening_phrase(_phugoid_shortenings(reference["points"])))


def modes_study(ac, doc) -> Study | None:
    """v3: the modes against JSBSim (FGLinearization), with the pulse check."""
    js = doc.get("jsbsim")
    if not js or not js["points"] or any("sp_wn_radps" not in p["seed"] for p in js["points"][:2]):
        return None  # no JSBSim run, or the seed model has no equilibrium at JSBSim's condition
    rows = []
    for p in js["points"]:
        s, j, pu = p["seed"], p["jsbsim"], (p["jsbsim_pulse"] or {}).get("phugoid") or {}
        rows.append({"altitude_m": p["altitude_m"], "mach": p["mach"], "mass_kg": p["mass_kg"], "m_s": p["static_margin"],
                     "sp_wn_seed_radps": s.get("sp_wn_radps"), "sp_wn_jsbsim_radps": j["sp_wn_radps"], "sp_zeta_seed": s.get("sp_zeta"),
                     "sp_zeta_jsbsim": j["sp_zeta"], "ph_period_seed_a4_s": s.get("ph_period_s"), "ph_period_jsbsim_a4_s": j["ph_period_s"],
                     "ph_period_seed_a5_s": s.get("ph5_period_s"), "ph_period_jsbsim_a5_s": j.get("ph5_period_s"),
                     "ph_period_pulse_s": pu.get("period_s")})
    table = pd.DataFrame(rows)
    first = js["points"][0]
    matched = js["points"][1]
    s0, s1, j = first["seed"], matched["seed"], first["jsbsim"]
    pulse = (first["jsbsim_pulse"] or {}).get("phugoid") or {}
    closer = abs(s1["sp_wn_radps"] - j["sp_wn_radps"]) < abs(s0["sp_wn_radps"] - j["sp_wn_radps"])
    closer = texts("validity.modes.closer" if closer else "validity.modes.not_closer")
    damped = texts("validity.modes.better_damped" if s1["sp_zeta"] > j["sp_zeta"] else "validity.modes.less_damped")
    longer = s1["ph_period_s"] > j["ph_period_s"]
    longer = texts("validity.modes.longer" if longer else "validity.modes.shorter")
    from flightdyn.model.aircraft import configure

    cfg = configure(ac, static_margin=0.2, mass_coeff=first["mass_coeff"])
    cla_seed, cla_js = float(np.asarray(cfg.cl_alpha).ravel()[0]), first["jsbsim_cl_alpha"]
    reference = doc.get("jsbsim_reference")
    mechanisms = _mechanisms(ac, js, reference if reference and len(reference["points"]) >= 2 else None)
    finding = texts("validity.modes.finding", model=js["model"], altitude_m=first["altitude_m"], closer=closer,
                    damped=damped, longer=longer, mechanisms=mechanisms,
                    **dict(mach=first["mach"], mass_t=first["mass_kg"] / 1000, js_sp_wn=j["sp_wn_radps"],
                              js_sp_zeta=j["sp_zeta"], js_ph_period=j["ph_period_s"], js_ph5_period=j["ph5_period_s"],
                              pulse_period=pulse.get("period_s", float("nan")), seed_sp_wn=s0["sp_wn_radps"],
                              seed_sp_zeta=s0["sp_zeta"], seed_ph_period=s0["ph_period_s"],
                              matched_sp_wn=s1["sp_wn_radps"], matched_sp_zeta=s1["sp_zeta"],
                              matched_ph_period=s1["ph_period_s"], js_static_margin=first["jsbsim_static_margin"],
                              cla_seed=cla_seed, cla_jsbsim=cla_js))

    return Study("v3", texts("validity.modes.title", model=js["model"]),
                 table, JsbsimPolesNumbers(points=rows, method=js["method"], model=js["model"], jsbsim_points=js["points"], reference=reference),
                 finding, jsbsim_poles_chart, table.round(3), subject=ac.name)


def approximations_study(ac, doc) -> Study:
    """v4: Lanchester and the two-state short period beside the exact modes."""
    pts = pd.DataFrame(doc["approximations"]["points"])
    s = doc["approximations"]["summary"]
    la4, la5, ld5 = s["lanchester_vs_a4"], s["lanchester_vs_a5"], s["lanchester_density_vs_a5"]
    finding = texts("validity.approximations.finding", longer_pct=100 * (1 / la4["median"] - 1),
                    **dict(la4_median=la4["median"], la4_min=la4["min"], la4_max=la4["max"], la5_median=la5["median"],
                              ld5_median=ld5["median"], zeta_ratio=s["lanchester_zeta_vs_a4"]["median"],
                              wn_error_pct=100 * abs(1 - s["sp_wn_2state"]["median"]),
                              zeta_error_pct=100 * abs(1 - s["sp_zeta_2state"]["median"])))
    table = pts[["altitude_m", "mach", "ph_period_a4_s", "ph_period_a5_s", "lanchester_s", "lanchester_density_s",
                 "sp_wn_radps", "sp_wn_2state_radps"]]

    from flightdyn.validation.approximations import lanchester_period

    v = np.linspace(pts["va_mps"].min(), pts["va_mps"].max(), 50)
    numbers = {"summary_ratios": s, "points": pts, "lanchester_curve": {"va_mps": v, "period_s": lanchester_period(v)}}
    return Study("v4", words("lanchester_and_the_textbook"), table, ApproximationsNumbers(**numbers), finding, approximations_chart,
                 table.round(3), subject=ac.name)


#: Limits the envelope figure (v1) draws: M_MO, V_MO, the ceiling and the load factor.
FIGURE_LIMITS = ("mmo", "vmo_kt", "ceiling_m", "load_factor_limit")


def missing_study(ac, doc) -> Study | None:
    """v0: what the aircraft's file leaves out of the comparison (one sentence each), or None."""
    from flightdyn.validation import headline

    missing = doc.get("missing") or []
    if not missing:
        return None
    said = {"limits": lambda: texts("validity.missing.limits"),
            "limits_partial": lambda: texts("validity.missing.limits_partial", keys=", ".join(ac.limits.missing())),
            "openap": lambda: texts("validity.missing.openap"), "jsbsim": lambda: texts("validity.missing.jsbsim"),
            "no_points": lambda: texts("validity.missing.no_points")}
    joined = in_languages(_sentences, tuple(said[key]() for key in missing))
    finding = texts("validity.missing.finding", name=ac.name, items=joined)
    numbers = {"missing": list(missing)}
    if not (doc.get("openap") or {}).get("points"):  # v2 carries the headline otherwise
        numbers["summary"] = {"validity": headline(doc)}
    return Study("v0", words("what_this_aircraft_s_data_leave_out"),
                 None, MissingDataNumbers(**numbers), finding, None)


def _studies(ac, doc) -> list[Study]:
    lim = doc.get("limits")
    drawable = lim is not None and all(lim.get(k) is not None for k in FIGURE_LIMITS)
    studies = [missing_study(ac, doc), limits_study(ac, doc) if drawable else None,
               drag_study(ac, doc) if (doc.get("openap") or {}).get("points") else None, modes_study(ac, doc),
               approximations_study(ac, doc) if doc["approximations"]["points"] else None]
    return [s for s in studies if s is not None]


def validity_studies(aircraft, *, jsbsim: bool = True) -> list[Study]:
    """The section: what is missing, limits, OpenAP, JSBSim, approximations (each left out when its data are)."""
    from flightdyn.validation import validate

    ac = require_aircraft(aircraft)
    return _studies(ac, validate(ac, jsbsim=jsbsim))


#: File names (without suffix) of the section's figures, by study key.
VALIDITY_FIGURE_NAMES = {"v1": "real_envelope", "v2": "drag_vs_mach", "v3": "poles_jsbsim", "v4": "approximations"}


def validity_figures(ac, doc: dict, *, lang: str = "en") -> dict:
    """The section's figures from a :func:`~flightdyn.validation.validate` document of ``ac``, by file name."""
    studies = [s for s in _studies(require_aircraft(ac), doc) if s.plotter is not None]
    return {VALIDITY_FIGURE_NAMES[s.key]: s.plot(lang=lang) for s in studies}
