"""The flight-envelope section of the report: status, handling levels and turn limits over
altitude x Mach (:mod:`flightdyn.envelope`)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from flightdyn.model.registry import get_aircraft
from flightdyn.studies.base import Study
from flightdyn.core.status import Status


def envelope_study(aircraft, *, static_margin: float = 0.2, mass_coeff: float = 0.5) -> Study:
    """One map figure and the areas of each status and level."""
    from flightdyn.envelope import envelope_maps
    from flightdyn.plotting.envelope import plot_envelope

    ac = get_aircraft(aircraft)
    ds = envelope_maps(ac, static_margin=static_margin, mass_coeff=mass_coeff)
    total = ds.status.size
    status_share = {k: float((ds.status.values == k).sum()) / total for k in np.unique(ds.status.values)}
    has = ds.level_overall.values > 0
    level_share = {int(k): float((ds.level_overall.values[has] == k).mean()) for k in np.unique(ds.level_overall.values[has])}
    model_bank = np.rad2deg(ds.model_max_bank.values)
    i = np.unravel_index(np.nanargmax(model_bank), model_bank.shape)
    best = {"altitude_m": float(ds.altitude.values[i[0]]), "mach": float(ds.mach.values[i[1]]),
            "bank_deg": float(model_bank[i]), "load_factor": float(1 / np.cos(np.deg2rad(model_bank[i])))}
    inside = ds.inside_envelope.values
    real_bank = np.where(inside, np.rad2deg(ds.max_bank.values), np.nan)
    j = np.unravel_index(np.nanargmax(real_bank), real_bank.shape)
    real_best = {"altitude_m": float(ds.altitude.values[j[0]]), "mach": float(ds.mach.values[j[1]]),
                 "bank_deg": float(real_bank[j]), "limited_by": str(ds.limited_by.values[j])}
    feasible = np.isin(ds.status.values, (Status.OK, Status.IDLE_LIMITED))
    outside_feasible = float((feasible & ~inside).sum()) / total
    numbers = {"status_share": status_share, "level_share": level_share, "steepest_turn": best,
               "steepest_real_turn": real_best, "ok_outside_real_envelope_share": outside_feasible,
               "static_margin": static_margin, "mass_coeff": mass_coeff}
    shares = ", ".join(f"{k} {100 * v:.0f}%" for k, v in status_share.items())
    from flightdyn.i18n import translate_fr

    shares_fr = ", ".join(f"{translate_fr(k)} {100 * v:.0f} %" for k, v in status_share.items())
    levels = ", ".join(f"Level {k} {100 * v:.0f}%" for k, v in level_share.items())
    niveaux = ", ".join(f"niveau {k} {100 * v:.0f} %" for k, v in level_share.items())
    en = (f"Over 0–11 000 m and M {ds.mach.values[0]:g}–{ds.mach.values[-1]:g} at k_m = {mass_coeff:g}, m_s = {static_margin:g}: "
          f"{shares} of the map. The no-equilibrium region (stall) is the slow, high corner, the thrust-limited one the fast, "
          f"low corner. Where an equilibrium exists the handling qualities (category {ds.attrs['category']}) are {levels}. "
          f"The model trims (status ok) on {100 * outside_feasible:.0f}% of the map beyond the real aircraft's V_MO/M_MO (black "
          f"line): the model allows it, the aircraft does not. The model alone would hold a level turn of {best['bank_deg']:.1f}° "
          f"(n = {best['load_factor']:.2f}) at {best['altitude_m']:.0f} m, M {best['mach']:g}; the aircraft is limited to 2.5 g "
          f"(CS-25.337), {real_best['bank_deg']:.1f}° of bank, reached inside the real envelope at {real_best['altitude_m']:.0f} m, "
          f"M {real_best['mach']:g} (limited by {real_best['limited_by']}).")
    def c(x, digits):
        return f"{x:.{digits}f}".rstrip("0").rstrip(".").replace(".", ",")

    fr = (f"Sur 0–11 000 m et M {ds.mach.values[0]:g}–{ds.mach.values[-1]:g} à k_m = {mass_coeff:g}, m_s = {static_margin:g} : "
          f"{shares_fr} de la carte. La zone sans équilibre (décrochage) est le coin lent et haut, la zone à poussée insuffisante le "
          f"coin rapide et bas. Là où l'équilibre existe les qualités de vol (catégorie {ds.attrs['category']}) sont : {niveaux}. "
          f"Le modèle s'équilibre (statut ok) sur {100 * outside_feasible:.0f} % de la carte au-delà des V_MO/M_MO de l'avion réel "
          f"(trait noir) : le modèle le permet, l'avion non. Le modèle seul tiendrait un virage en palier de "
          f"{c(best['bank_deg'], 1)}° (n = {c(best['load_factor'], 2)}) à {best['altitude_m']:.0f} m, M {c(best['mach'], 4)} ; "
          f"l'avion est limité à 2,5 g (CS-25.337), soit {c(real_best['bank_deg'], 1)}° d'inclinaison, atteints dans le domaine "
          f"réel à {real_best['altitude_m']:.0f} m, M {c(real_best['mach'], 4)} (limité par : "
          f"{ {'load-factor': 'le facteur de charge', 'thrust': 'la poussée', 'stall': 'le décrochage'}.get(real_best['limited_by'], real_best['limited_by'])}).")
    table = pd.DataFrame({"status": list(status_share), "share of the map": list(status_share.values())})

    def plot(study, fig, lang, ax=None):
        plot_envelope(study.data, lang=lang, fig=fig)

    return Study("e1", {"en": "Flight envelope: trim, handling qualities, turns", "fr": "Domaine de vol : trim, qualités de vol, virages"},
                 ds, numbers, {"en": en, "fr": fr}, plot, table.round(3))


def envelope_studies(aircraft) -> list[Study]:
    """The envelope section."""
    return [envelope_study(aircraft)]
