"""The flight-envelope section of the report: status, handling levels and turn limits over
altitude x Mach (:mod:`flightdyn.envelope`)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from flightdyn.model.registry import get_aircraft
from flightdyn.studies.base import Study
from flightdyn.studies.prose import both, listed, texts
from flightdyn.studies.validity import decimal
from flightdyn.core.status import Status


def _limited_by(reason: str):
    """What limits the bank, in words of each language (an unknown reason as it is)."""
    if reason not in ("load-factor", "thrust", "stall"):
        return reason
    return texts("envelope.limited_by.load_factor" if reason == "load-factor" else
                 "envelope.limited_by.thrust" if reason == "thrust" else "envelope.limited_by.stall")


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
    from flightdyn.i18n import translate_fr

    shares = listed("envelope.share", [{"status": {"en": k, "fr": translate_fr(k)}, "pct": 100 * v}
                                       for k, v in status_share.items()])
    levels = listed("envelope.level", [{"level": k, "pct": 100 * v} for k, v in level_share.items()])
    en, fr = both("envelope.finding", mach_lo=ds.mach.values[0], mach_hi=ds.mach.values[-1], mass_coeff=mass_coeff,
                  static_margin=static_margin, shares=shares, category=ds.attrs["category"], levels=levels,
                  outside_pct=100 * outside_feasible, altitude_m=best["altitude_m"],
                  real_altitude_m=real_best["altitude_m"], limited_by=_limited_by(real_best["limited_by"]),
                  **decimal(trim_zeros=True, bank_deg=best["bank_deg"], load_factor=best["load_factor"],
                            mach=best["mach"], real_bank_deg=real_best["bank_deg"], real_mach=real_best["mach"]))
    table = pd.DataFrame({"status": list(status_share), "share of the map": list(status_share.values())})

    def plot(study, fig, lang, ax=None):
        plot_envelope(study.data, lang=lang, fig=fig)

    return Study("e1", {"en": "Flight envelope: trim, handling qualities, turns", "fr": "Domaine de vol : trim, qualités de vol, virages"},
                 ds, numbers, {"en": en, "fr": fr}, plot, table.round(3))


def envelope_studies(aircraft) -> list[Study]:
    """The envelope section."""
    return [envelope_study(aircraft)]
