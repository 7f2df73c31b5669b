"""The flight-envelope section of the report: status, handling levels and turn limits over
altitude x Mach (:mod:`flightdyn.envelope`)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from flightdyn.model.aircraft import require_aircraft
from flightdyn.model.limits import limits_known, real_limits
from flightdyn.studies.base import Study
from flightdyn.studies.results import EnvelopeNumbers
from flightdyn.studies.prose import listed, texts, translated, words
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
    from flightdyn.plotting.envelope import envelope_chart

    ac = require_aircraft(aircraft)
    ds = envelope_maps(ac, static_margin=static_margin, mass_coeff=mass_coeff)
    total = ds.status.size
    status_share = {k: float((ds.status.values == k).sum()) / total for k in np.unique(ds.status.values)}
    has = ds.level_overall.values > 0
    level_share = {int(k): float((ds.level_overall.values[has] == k).mean()) for k in np.unique(ds.level_overall.values[has])}
    feasible = np.isin(ds.status.values, (Status.OK, Status.IDLE_LIMITED))

    shares = listed("envelope.share", [{"status": translated(k), "pct": 100 * v}
                                       for k, v in status_share.items()])
    axes_values = dict(altitude_lo=ds.altitude.values[0], altitude_hi=ds.altitude.values[-1],
                       mach_lo=ds.mach.values[0], mach_hi=ds.mach.values[-1], mass_coeff=mass_coeff,
                       static_margin=static_margin)
    numbers = {"status_share": status_share, "level_share": level_share, "static_margin": static_margin,
               "mass_coeff": mass_coeff}
    model_bank = np.rad2deg(ds.model_max_bank.values)
    if not np.isfinite(model_bank).any():  # nothing trims: say so, the maps stay (one status)
        finding = texts("envelope.no_trim", shares=shares, **axes_values)
        numbers.update(steepest_turn=None, steepest_real_turn=None, ok_outside_real_envelope_share=0.0)
    else:
        i = np.unravel_index(np.nanargmax(model_bank), model_bank.shape)
        best = {"altitude_m": float(ds.altitude.values[i[0]]), "mach": float(ds.mach.values[i[1]]),
                "bank_deg": float(model_bank[i]), "load_factor": float(1 / np.cos(np.deg2rad(model_bank[i])))}
        model_values = dict(altitude_m=best["altitude_m"], **dict(bank_deg=best["bank_deg"],
                                                                     load_factor=best["load_factor"], mach=best["mach"]))
        inside = ds.inside_envelope.values
        real_bank = np.where(inside, np.rad2deg(ds.max_bank.values), np.nan)
        numbers["steepest_turn"] = best
        if limits_known(ac) and np.isfinite(real_bank).any():
            j = np.unravel_index(np.nanargmax(real_bank), real_bank.shape)
            real_best = {"altitude_m": float(ds.altitude.values[j[0]]), "mach": float(ds.mach.values[j[1]]),
                         "bank_deg": float(real_bank[j]), "limited_by": str(ds.limited_by.values[j])}
            outside_feasible = float((feasible & ~inside).sum()) / total
            turns = texts("envelope.real", outside_pct=100 * outside_feasible, real_altitude_m=real_best["altitude_m"],
                          limited_by=_limited_by(real_best["limited_by"]), **model_values,
                          **dict(real_bank_deg=real_best["bank_deg"], real_mach=real_best["mach"],
                                    n_limit=real_limits(ac).load_factor_limit))
        else:
            real_best, outside_feasible = None, None
            turns = texts("envelope.no_limits", **model_values)
        numbers.update(steepest_real_turn=real_best, ok_outside_real_envelope_share=outside_feasible)
        levels = listed("envelope.level", [{"level": k, "pct": 100 * v} for k, v in level_share.items()])
        finding = texts("envelope.finding", shares=shares, category=ds.attrs["category"], levels=levels, turns=turns,
                        **axes_values)
    table = pd.DataFrame({"status": list(status_share), "share of the map": list(status_share.values())})

    return Study("e1", words("flight_envelope_trim_handling"),
                 ds, EnvelopeNumbers(**numbers), finding, envelope_chart, table.round(3), subject=ac.full_name)


def envelope_studies(aircraft) -> list[Study]:
    """The envelope section."""
    return [envelope_study(aircraft)]
