"""The report's section "How real is the model?" (« Le modèle face aux avions réels »).

Built from one :func:`flightdyn.validation.validate` document: the real limits over the model's
envelope, drag and thrust against OpenAP, the modes against JSBSim, the textbook approximations.
Every finding is written from the numbers, in English and in French.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from flightdyn.model.registry import get_aircraft
from flightdyn.i18n import pick, text
from flightdyn.studies.base import Study
from flightdyn.plotting.style import axes, label_axes


def _n(x, digits: int = 2, lang: str = "en") -> str:
    """A number with a decimal point (en) or a decimal comma (fr)."""
    s = f"{x:.{digits}f}"
    return s.replace(".", ",") if lang == "fr" else s


def _envelope_figure(ac, fig, lang):
    from flightdyn.envelope import STATUS_CODES
    from flightdyn.analysis.grid import SEED_ALTITUDES, SEED_MACHS
    from flightdyn.model.limits import max_operating_mach, real_limits
    from flightdyn.analysis.trim import trim
    from matplotlib.colors import BoundaryNorm, ListedColormap

    alt = np.linspace(0.0, 11000.0, 45)
    mach = np.round(np.linspace(0.25, 0.9, 53), 4)
    tr = trim(ac, altitude=alt[:, None], mach=mach[None, :], static_margin=0.2, mass_coeff=0.5)
    codes = np.vectorize(STATUS_CODES.get)(np.asarray(tr.status))
    a = axes(fig)
    from flightdyn.core.palette import status_colours

    cmap = ListedColormap(status_colours())
    a.pcolormesh(mach, alt, codes, cmap=cmap, norm=BoundaryNorm(np.arange(-0.5, 5.5), cmap.N), shading="nearest",
                 rasterized=True)
    lim = real_limits(ac)
    a.plot(max_operating_mach(ac, alt), alt, "k-", lw=2.5,
           label=pick(f"real limit: V_MO {lim.vmo_kt:g} kt CAS, M_MO {lim.mmo:g}",
                      f"limite réelle : V_MO {lim.vmo_kt:g} kt CAS, M_MO {_n(lim.mmo, 2, 'fr')}", lang))
    hh, mm = np.meshgrid(SEED_ALTITUDES, SEED_MACHS, indexing="ij")
    from flightdyn.model.limits import inside_envelope

    inside = inside_envelope(ac, hh, mm).inside
    a.plot(mm[inside], hh[inside], "o", mfc="white", mec="k", ms=7, label=pick("seed grid, inside", "grille du cours, dans le domaine", lang))
    a.plot(mm[~inside], hh[~inside], "X", color="#e41a1c", mec="k", ms=9,
           label=pick("seed grid, outside (above V_MO)", "grille du cours, hors domaine (au-delà de V_MO)", lang))
    a.set_xlabel(text("mach", lang))
    a.set_ylabel(text("altitude_m", lang))
    a.set_title(pick(f"{ac.name}: the model's trim statuses (green ok, yellow thrust-limited, grey no equilibrium) "
                     f"and the real envelope\n ceiling {lim.ceiling:g} m is above the model's 11 000 m",
                     f"{ac.name} : statuts de trim du modèle (vert ok, jaune poussée insuffisante, gris sans équilibre) "
                     f"et domaine réel\n plafond {lim.ceiling:g} m au-dessus des 11 000 m du modèle", lang), fontsize=11)
    a.legend(loc="lower left", fontsize=10)


def limits_study(ac, doc) -> Study:
    """v1: the real limits, and the seed-grid points outside them."""
    lim, g = doc["limits"], doc["grid"]
    by = g["by_reason"]
    reasons_en = ", ".join(f"{v} {k}" for k, v in by.items()) or "none"
    reasons_fr = ", ".join(f"{v} {k.replace('above', 'au-delà de')}" for k, v in by.items()) or "aucun"
    en = (f"The {ac.name} is certified to M_MO {lim['mmo']:g}, V_MO {lim['vmo_kt']:g} kt CAS, a ceiling of {lim['ceiling_m']:g} m "
          f"and +{lim['load_factor_limit']:g} g (CS-25.337, clean; OpenAP {lim['openap_type']}). The model knows none of these: "
          f"{g['outside']} of the {g['points']} points of the seed's grid lie outside the real envelope ({reasons_en}) — "
          f"low and fast, where the model still trims. They are kept (the course asks for them) and flagged "
          f"inside_envelope = false. The load-factor limit caps every turn at {np.rad2deg(np.arccos(1 / lim['load_factor_limit'])):.2f}° of bank.")
    article = "L'" if ac.name[0] in "AEIOU" else "Le "
    fr = (f"{article}{ac.name} est certifié à M_MO {_n(lim['mmo'], 2, 'fr')}, V_MO {lim['vmo_kt']:g} kt CAS, un plafond de "
          f"{lim['ceiling_m']:g} m et +{_n(lim['load_factor_limit'], 1, 'fr')} g (CS-25.337, lisse ; OpenAP {lim['openap_type']}). "
          f"Le modèle n'en connaît aucune : {g['outside']} des {g['points']} points de la grille du cours sont hors du domaine réel "
          f"({reasons_fr}) — bas et rapides, là où le modèle s'équilibre encore. Ils sont gardés (le cours les demande) et "
          f"marqués inside_envelope = false. La limite de facteur de charge borne tout virage à "
          f"{_n(np.rad2deg(np.arccos(1 / lim['load_factor_limit'])), 2, 'fr')}° d'inclinaison.")
    table = pd.DataFrame({"limit": ["M_MO", "V_MO (kt CAS)", "ceiling (m)", "MTOW (kg)", "OEW (kg)", "n limit"],
                          "value": [lim["mmo"], lim["vmo_kt"], lim["ceiling_m"], lim["mtow_kg"], lim["oew_kg"],
                                    lim["load_factor_limit"]],
                          "source": [lim["source"][k] for k in ("mmo", "vmo_kt", "ceiling_m", "mtow_kg", "oew_kg",
                                                                "load_factor_limit")]})

    def plot(study, fig, lang, ax=None):
        _envelope_figure(ac, fig, lang)

    return Study("v1", {"en": "The real limits over the model's envelope", "fr": "Les limites réelles sur le domaine du modèle"},
                 table, {"grid": g, "limits": {k: v for k, v in lim.items() if k != "source"}}, {"en": en, "fr": fr},
                 plot, table)


def drag_study(ac, doc) -> Study:
    """v2: drag, thrust and L/D against OpenAP."""
    from flightdyn.validation import headline
    from flightdyn.validation.openap_compare import drag_curves

    oa = doc["openap"]
    r, ld, pol = oa["ratios"], oa["ld_max"], oa["polar"]
    curves = drag_curves(ac)
    note_en = f"; OpenAP's {oa['aircraft']} data: {doc['limits']['note']}" if doc["limits"]["note"] else ""
    note_fr = f" ; données {oa['aircraft']} d'OpenAP, faute de fichier B737-300" if doc["limits"]["note"] else ""
    d, t = r["drag_ratio"], r["thrust_ratio_cruise"]
    frame = pd.DataFrame(oa["points"])
    by_alt = frame.groupby("altitude_m")["thrust_ratio_cruise"].median()
    t_lo, t_hi = float(by_alt.iloc[0]), float(by_alt.iloc[-1])
    trend_en, trend_fr = ("grows", "croît") if t_hi > t_lo else ("falls", "décroît")
    cd0x, kx = pol["seed_cd0"] / pol["openap_cd0"], pol["seed_k"] / pol["openap_k"]
    en = (f"At the {len(oa['points'])} seed-grid trims inside the envelope (m_s {oa['static_margin']:g}, k_m {oa['mass_coeff']:g}, "
          f"same mass, altitude and true airspeed{note_en}), the seed's drag is a median {d['median']:.2f}x OpenAP's clean drag "
          f"({d['min']:.2f}–{d['max']:.2f}x) and its maximum thrust {t['median']:.2f}x OpenAP's cruise thrust "
          f"({r['thrust_ratio_climb']['median']:.2f}x its climb thrust at {oa['climb_roc_ftmin']:g} ft/min). Its L/D max is "
          f"{ld['seed']:.1f} at C_L {ld['cl_seed']:.2f}, against OpenAP's {ld['openap']:.1f} at C_L {ld['cl_openap']:.2f}. Why: the "
          f"trimmed polar fits C_D = {pol['seed_cd0']:.4f} + {pol['seed_k']:.4f} C_L², against OpenAP's {pol['openap_cd0']:.3f} + "
          f"{pol['openap_k']:.3f} C_L²: its zero-lift drag is {cd0x:.2f}x OpenAP's (the seed's C_D0 = 0.025 plus the trim drag "
          f"of the tail that balances C_m0 = −0.59), its induced factor {kx:.2f}x (wing and tail, no Oswald factor); so L/D max "
          f"sits at a higher C_L and a lower value. The thrust ratio {trend_en} with altitude (median {t_lo:.2f}x at the lowest "
          f"altitude, {t_hi:.2f}x at the highest): the (ρ/ρ0)^0.6 lapse of eq. (24) against OpenAP's engine model.")
    fr = (f"Aux {len(oa['points'])} points de trim de la grille du cours situés dans le domaine (m_s {_n(oa['static_margin'], 1, 'fr')}, "
          f"k_m {_n(oa['mass_coeff'], 1, 'fr')}, même masse, altitude et vitesse propre{note_fr}), la traînée du modèle vaut en "
          f"médiane {_n(d['median'], 2, 'fr')} fois la traînée lisse d'OpenAP ({_n(d['min'], 2, 'fr')} à {_n(d['max'], 2, 'fr')}) et sa "
          f"poussée maximale {_n(t['median'], 2, 'fr')} fois la poussée de croisière d'OpenAP ({_n(r['thrust_ratio_climb']['median'], 2, 'fr')} "
          f"fois sa poussée de montée à {oa['climb_roc_ftmin']:g} ft/min). Sa finesse maximale est {_n(ld['seed'], 1, 'fr')} à "
          f"C_L {_n(ld['cl_seed'], 2, 'fr')}, contre {_n(ld['openap'], 1, 'fr')} à C_L {_n(ld['cl_openap'], 2, 'fr')} pour OpenAP. "
          f"Pourquoi : la polaire équilibrée s'ajuste en C_D = {_n(pol['seed_cd0'], 4, 'fr')} + {_n(pol['seed_k'], 4, 'fr')} C_L², "
          f"contre {_n(pol['openap_cd0'], 3, 'fr')} + {_n(pol['openap_k'], 3, 'fr')} C_L² pour OpenAP : sa traînée à portance nulle "
          f"vaut {_n(cd0x, 2, 'fr')} fois celle d'OpenAP (le C_D0 = 0,025 du cours plus la traînée d'équilibrage de l'empennage qui "
          f"compense C_m0 = −0,59), son coefficient induit {_n(kx, 2, 'fr')} fois (aile et empennage, sans coefficient d'Oswald) ; "
          f"la finesse maximale se place donc à un C_L plus élevé et à une valeur plus faible. Le rapport des poussées {trend_fr} "
          f"avec l'altitude (médiane {_n(t_lo, 2, 'fr')} à l'altitude la plus basse, {_n(t_hi, 2, 'fr')} à la plus haute) : la loi "
          f"en (ρ/ρ0)^0,6 de l'éq. (24) face au modèle moteur d'OpenAP.")
    table = pd.DataFrame(oa["points"])[["altitude_m", "mach", "mass_kg", "drag_seed_n", "drag_openap_n", "drag_ratio",
                                        "thrust_ratio_cruise", "thrust_ratio_climb"]]

    def plot(study, fig, lang, ax=None):
        a = axes(fig, ax=ax)
        for k, h in enumerate(curves["altitude"]):
            c = f"C{k}"
            a.plot(curves["mach"], curves["drag_seed"][k] / 1000, "-", color=c,
                   label=pick(f"seed model, {h:g} m", f"modèle du cours, {h:g} m", lang))
            a.plot(curves["mach"], curves["drag_openap"][k] / 1000, "--", color=c,
                   label=pick(f"OpenAP clean, {h:g} m", f"OpenAP lisse, {h:g} m", lang))
            out = ~curves["inside"][k]
            if out.any():
                a.axvspan(curves["mach"][out].min(), curves["mach"][out].max(), color=c, alpha=0.08)
        a.set_xlabel(text("mach", lang))
        a.set_ylabel(pick("drag in level flight (kN)", "traînée en palier (kN)", lang))
        a.set_title(pick(f"{ac.name}: drag at trim, m = {curves['mass'] / 1000:.1f} t (shaded: above V_MO)",
                         f"{ac.name} : traînée à l'équilibre, m = {_n(curves['mass'] / 1000, 1, 'fr')} t (grisé : au-delà de V_MO)",
                         lang))
        a.legend()

    return Study("v2", {"en": "Drag, thrust and L/D against OpenAP", "fr": "Traînée, poussée et finesse face à OpenAP"},
                 table, {"ratios": r, "ld_max": ld, "polar": pol, "summary": {"validity": headline(doc)}},
                 {"en": en, "fr": fr}, plot, table.round(3))


def modes_study(ac, doc) -> Study | None:
    """v3: the modes against JSBSim (FGLinearization), with the pulse check."""
    js = doc.get("jsbsim")
    if not js or not js["points"]:
        return None
    rows = []
    for p in js["points"]:
        s, j, pu = p["seed"], p["jsbsim"], (p["jsbsim_pulse"] or {}).get("phugoid") or {}
        rows.append({"altitude_m": p["altitude_m"], "mach": p["mach"], "mass_kg": p["mass_kg"], "m_s": p["static_margin"],
                     "sp_wn seed": s.get("sp_wn_radps"), "sp_wn JSBSim": j["sp_wn_radps"], "sp_zeta seed": s.get("sp_zeta"),
                     "sp_zeta JSBSim": j["sp_zeta"], "T_ph seed (A4)": s.get("ph_period_s"), "T_ph JSBSim (4)": j["ph_period_s"],
                     "T_ph seed (A5)": s.get("ph5_period_s"), "T_ph JSBSim (5)": j.get("ph5_period_s"),
                     "T_ph pulse fit": pu.get("period_s")})
    table = pd.DataFrame(rows)
    first = js["points"][0]
    matched = js["points"][1]
    s0, s1, j = first["seed"], matched["seed"], first["jsbsim"]
    pulse = (first["jsbsim_pulse"] or {}).get("phugoid") or {}
    closer = abs(s1["sp_wn_radps"] - j["sp_wn_radps"]) < abs(s0["sp_wn_radps"] - j["sp_wn_radps"])
    closer_en, closer_fr = ("brings together", "rapproche") if closer else ("does not bring together", "ne rapproche pas")
    damp_en, damp_fr = ("better", "plus") if s1["sp_zeta"] > j["sp_zeta"] else ("less", "moins")
    longer = s1["ph_period_s"] > j["ph_period_s"]
    longer_en, longer_fr = ("is longer", "est plus longue") if longer else ("is shorter", "est plus courte")
    drops = [100 * (1 - m["ph5_period_s"] / m["ph_period_s"]) for p in js["points"] for m in (p["seed"], p["jsbsim"])
             if m.get("ph5_period_s")]
    drop_lo, drop_hi = min(drops), max(drops)
    from flightdyn.model.aircraft import configure

    cfg = configure(ac, static_margin=0.2, mass_coeff=first["mass_coeff"])
    cla_seed, cla_js = float(np.asarray(cfg.cl_alpha).ravel()[0]), first["jsbsim_cl_alpha"]
    weak_en = (" JSBSim's A320 file has C_mα near −4.4 /rad (a static margin near 0.85): a weak reference for the short "
               "period." if js["model"] == "A320" else "")
    weak_fr = (" Le fichier A320 de JSBSim a un C_mα proche de −4,4 /rad (marge statique proche de 0,85) : une référence "
               "fragile pour l'oscillation d'incidence." if js["model"] == "A320" else "")
    en = (f"JSBSim's {js['model']}, trimmed at {first['altitude_m']:g} m, M {first['mach']:g}, {first['mass_kg'] / 1000:.1f} t "
          f"(its own mass) and linearized by FGLinearization: short period ω_n {j['sp_wn_radps']:.2f} rad/s, ζ {j['sp_zeta']:.2f}; "
          f"phugoid {j['ph_period_s']:.1f} s (4 states), {j['ph5_period_s']:.1f} s with altitude, and {pulse.get('period_s', float('nan')):.1f} s "
          f"fitted on its non-linear response to an elevator pulse. The seed model at the same mass, altitude and Mach gives "
          f"ω_n {s0['sp_wn_radps']:.2f} rad/s, ζ {s0['sp_zeta']:.2f}, phugoid {s0['ph_period_s']:.1f} s at m_s 0.2, and "
          f"ω_n {s1['sp_wn_radps']:.2f}, ζ {s1['sp_zeta']:.2f}, {s1['ph_period_s']:.1f} s at JSBSim's static margin "
          f"{first['jsbsim_static_margin']:.2f}. Matching the static margin {closer_en} the frequencies; the seed's short period is "
          f"{damp_en} damped (the seed's C_mq comes from its tail volume alone), and its phugoid {longer_en} (seed L/D and thrust "
          f"law against JSBSim's tables). The lift slopes differ too: C_Lα {cla_seed:.2f} /rad in the seed model, "
          f"{cla_js:.2f} /rad in JSBSim's tables, and ω_sp² grows with −C_mα = m_s C_Lα. The density gradient shortens the phugoid by {drop_lo:.0f}–{drop_hi:.0f}% in both "
          f"models (4 states → 5).{weak_en}")
    fr = (f"Le {js['model']} de JSBSim, équilibré à {first['altitude_m']:g} m, M {_n(first['mach'], 1, 'fr')}, "
          f"{_n(first['mass_kg'] / 1000, 1, 'fr')} t (sa propre masse) et linéarisé par FGLinearization : oscillation d'incidence "
          f"ω_n {_n(j['sp_wn_radps'], 2, 'fr')} rad/s, ζ {_n(j['sp_zeta'], 2, 'fr')} ; phugoïde {_n(j['ph_period_s'], 1, 'fr')} s "
          f"(4 états), {_n(j['ph5_period_s'], 1, 'fr')} s avec l'altitude, et {_n(pulse.get('period_s', float('nan')), 1, 'fr')} s "
          f"ajustée sur sa réponse non linéaire à une impulsion de profondeur. Le modèle du cours à même masse, altitude et Mach "
          f"donne ω_n {_n(s0['sp_wn_radps'], 2, 'fr')} rad/s, ζ {_n(s0['sp_zeta'], 2, 'fr')}, phugoïde {_n(s0['ph_period_s'], 1, 'fr')} s "
          f"à m_s 0,2, et ω_n {_n(s1['sp_wn_radps'], 2, 'fr')}, ζ {_n(s1['sp_zeta'], 2, 'fr')}, {_n(s1['ph_period_s'], 1, 'fr')} s à la "
          f"marge statique de JSBSim, {_n(first['jsbsim_static_margin'], 2, 'fr')}. Égaliser la marge statique {closer_fr} les "
          f"pulsations ; l'oscillation d'incidence du cours est {damp_fr} amortie (son C_mq vient du seul volume d'empennage), et "
          f"sa phugoïde {longer_fr} (finesse et loi de poussée du cours face aux tables de JSBSim). Les pentes de portance diffèrent aussi : "
          f"C_Lα {_n(cla_seed, 2, 'fr')} /rad dans le modèle du cours, {_n(cla_js, 2, 'fr')} /rad dans les tables de JSBSim, "
          f"et ω_sp² croît avec −C_mα = m_s C_Lα. Le gradient de densité "
          f"raccourcit la phugoïde de {drop_lo:.0f} à {drop_hi:.0f} % dans les deux modèles (4 états → 5).{weak_fr}")

    def plot(study, fig, lang, ax=None):
        grid = axes(fig, 1, 2)
        altitudes = sorted({p["altitude_m"] for p in js["points"]})
        for p in js["points"]:
            colour = f"C{altitudes.index(p['altitude_m'])}"
            entries = [(p["seed"], "s" if p["matched"] else "o",
                        pick("seed", "cours", lang) + f", {p['altitude_m']:g} m, m_s {_n(p['static_margin'], 2, lang)}")]
            if not p["matched"]:
                entries.append((p["jsbsim"], "X", f"JSBSim {js['model']}, {p['altitude_m']:g} m, m_s "
                                                  f"{_n(p['jsbsim_static_margin'], 2, lang)}"))
            for src, marker, label in entries:
                if src.get("sp_zeta") is None:
                    continue
                for a, key in ((grid[0, 0], "sp"), (grid[0, 1], "ph")):
                    z = src[f"{key}_zeta"]
                    wn = src["sp_wn_radps"] if key == "sp" else 2 * np.pi / src["ph_period_s"] / np.sqrt(1 - z * z)
                    a.plot(-z * wn, wn * np.sqrt(1 - z * z), marker, color=colour, ms=10, label=label)
        grid[0, 0].set_title(pick("short period", "oscillation d'incidence", lang))
        grid[0, 1].set_title(pick("phugoid (4 states)", "phugoïde (4 états)", lang))
        for a in grid[0, :]:
            a.set_xlabel(text("real", lang))
            a.set_ylabel(text("imag", lang))
            a.legend(fontsize=9)
        fig.suptitle(pick(f"{ac.name}: poles of the seed model and of JSBSim's {js['model']}",
                          f"{ac.name} : pôles du modèle du cours et du {js['model']} de JSBSim", lang))

    return Study("v3", {"en": f"Modes against JSBSim's {js['model']}", "fr": f"Modes face au {js['model']} de JSBSim"},
                 table, {"points": rows, "method": js["method"]}, {"en": en, "fr": fr}, plot, table.round(3))


def approximations_study(ac, doc) -> Study:
    """v4: Lanchester and the two-state short period beside the exact modes."""
    pts = pd.DataFrame(doc["approximations"]["points"])
    s = doc["approximations"]["summary"]
    la4, la5, ld5 = s["lanchester_vs_a4"], s["lanchester_vs_a5"], s["lanchester_density_vs_a5"]
    en = (f"Over the seed-grid points inside the envelope, Lanchester's π√2 V/g is {la4['median']:.2f}x the A4 phugoid period "
          f"({la4['min']:.2f}–{la4['max']:.2f}) and {la5['median']:.2f}x the A5 one; the density-gradient correction "
          f"(ω² = 2g²/V² − g ρ'/ρ) gives {ld5['median']:.2f}x A5 — it shortens the period as A5 does, but the thrust and drag "
          f"terms Lanchester neglects keep the exact period {100 * (1 / la4['median'] - 1):.0f}% longer. Lanchester's damping "
          f"1/(√2 L/D) is {s['lanchester_zeta_vs_a4']['median']:.2f}x the exact one. The two-state short period [α, q] is exact "
          f"to {100 * abs(1 - s['sp_wn_2state']['median']):.2f}% in ω_n and {100 * abs(1 - s['sp_zeta_2state']['median']):.2f}% in ζ: "
          f"the modes are well separated.")
    fr = (f"Sur les points de la grille du cours situés dans le domaine, la formule de Lanchester π√2 V/g vaut "
          f"{_n(la4['median'], 2, 'fr')} fois la période de la phugoïde de A4 ({_n(la4['min'], 2, 'fr')} à {_n(la4['max'], 2, 'fr')}) et "
          f"{_n(la5['median'], 2, 'fr')} fois celle de A5 ; la correction du gradient de densité (ω² = 2g²/V² − g ρ'/ρ) donne "
          f"{_n(ld5['median'], 2, 'fr')} fois A5 — elle raccourcit la période comme A5, mais les termes de poussée et de traînée "
          f"que Lanchester néglige gardent la période exacte {100 * (1 / la4['median'] - 1):.0f} % plus longue. L'amortissement de "
          f"Lanchester 1/(√2 f) vaut {_n(s['lanchester_zeta_vs_a4']['median'], 2, 'fr')} fois l'amortissement exact. "
          f"L'approximation à deux états [α, q] de l'oscillation d'incidence est exacte à "
          f"{_n(100 * abs(1 - s['sp_wn_2state']['median']), 2, 'fr')} % près en ω_n et {_n(100 * abs(1 - s['sp_zeta_2state']['median']), 2, 'fr')} % "
          f"en ζ : les modes sont bien séparés.")
    table = pts[["altitude_m", "mach", "ph_period_a4_s", "ph_period_a5_s", "lanchester_s", "lanchester_density_s",
                 "sp_wn_radps", "sp_wn_2state_radps"]]

    def plot(study, fig, lang, ax=None):
        a = axes(fig, ax=ax)
        a.plot(pts["va_mps"], pts["ph_period_a4_s"], "o", label=pick("exact, A4", "exacte, A4", lang))
        a.plot(pts["va_mps"], pts["ph_period_a5_s"], "s", label=pick("exact, A5 (with altitude)", "exacte, A5 (avec l'altitude)", lang))
        v = np.linspace(pts["va_mps"].min(), pts["va_mps"].max(), 50)
        from flightdyn.validation.approximations import lanchester_period

        a.plot(v, lanchester_period(v), "k-", label="Lanchester π√2 V/g")
        a.plot(pts["va_mps"], pts["lanchester_density_s"], "k+", ms=9,
               label=pick("Lanchester with the density gradient", "Lanchester avec le gradient de densité", lang))
        label_axes(a, text("va_mps", lang), pick("phugoid period (s)", "période de la phugoïde (s)", lang),
                   pick(f"{ac.name}: phugoid period, exact and approximate",
                        f"{ac.name} : période de la phugoïde, exacte et approchée", lang))

    return Study("v4", {"en": "Lanchester and the textbook approximations", "fr": "Lanchester et les approximations classiques"},
                 table, {"summary_ratios": s}, {"en": en, "fr": fr}, plot, table.round(3))


def validity_studies(aircraft, *, jsbsim: bool = True) -> list[Study]:
    """The section: limits, OpenAP, JSBSim, approximations (JSBSim left out if it cannot run)."""
    from flightdyn.validation import validate

    ac = get_aircraft(aircraft)
    doc = validate(ac, jsbsim=jsbsim)
    studies = [limits_study(ac, doc), drag_study(ac, doc), modes_study(ac, doc), approximations_study(ac, doc)]
    return [s for s in studies if s is not None]


def validity_figures(doc: dict, *, lang: str = "en") -> dict:
    """The section's figures from a :func:`~flightdyn.validation.validate` document, by study key."""
    ac = get_aircraft(doc["aircraft"])
    studies = [limits_study(ac, doc), drag_study(ac, doc), modes_study(ac, doc), approximations_study(ac, doc)]
    names = {"v1": "real_envelope", "v2": "drag_vs_mach", "v3": "poles_jsbsim", "v4": "approximations"}
    return {names[s.key]: s.plot(lang=lang) for s in studies if s is not None}
