"""Flat JSON-ready records of trims and modes: the public contract of the CLI and the web API.

Field names follow SPEC "Public contract"; numbers are SI with the unit in the name, and
``None`` (JSON null) where a value does not exist (no equilibrium, real mode pair, stable mode's
time to double). Single trims and grid points go through the same :func:`point_record`.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from flightdyn.analysis.linear import LinearModel
from flightdyn.analysis.modes import ModeTable
from flightdyn.core.jsonable import finite_or_none
from flightdyn.analysis.trim import TrimResult
from flightdyn.core.status import EQUILIBRIUM_STATUSES

if TYPE_CHECKING:
    import xarray

_MODE_KEYS = ("wn", "zeta", "period", "t_half", "t_double")


_num = finite_or_none  # the records' short name


def _list(values):
    return [_num(v) for v in np.asarray(values, dtype=float).ravel()]


def eigen_list(eigs) -> list:
    """[[re, im], …] with nulls for missing values."""
    return [[_num(e.real), _num(e.imag)] for e in np.asarray(eigs, dtype=complex).ravel()]


def mode_fields(eigenvalue, wn, zeta, period, t_half, t_double, oscillatory) -> dict:
    """``{"re", "im", "wn_radps", "zeta", "period_s", "t_half_s", "t_double_s", "oscillatory"}``."""
    eig = complex(eigenvalue)
    return {
        "re": _num(eig.real),
        "im": _num(eig.imag),
        "wn_radps": _num(wn),
        "zeta": _num(zeta),
        "period_s": _num(period),
        "t_half_s": _num(t_half),
        "t_double_s": _num(t_double),
        "oscillatory": bool(oscillatory) if math.isfinite(eig.real) else None,
    }


def envelope_fields(p: dict) -> dict:
    """``inside_envelope`` (bool, null if the aircraft's real limits are unknown) and
    ``envelope_reason`` (null inside) of a point, from ``p`` or from :mod:`flightdyn.model.limits`."""
    from flightdyn.model.limits import UNKNOWN_REASON, inside_envelope, reason_text

    if "envelope_code" in p:
        inside, reason = int(p["envelope_code"]) == 0, str(reason_text(p["envelope_code"]))
    elif (p.get("aircraft_object") or p.get("aircraft")) is not None:
        chk = inside_envelope(p.get("aircraft_object") or p["aircraft"], p["altitude"], p["mach"], mass=p["mass"],
                              load_factor=p.get("load_factor", 1.0))
        inside, reason = bool(chk.inside), str(chk.reason)
    else:
        return {"inside_envelope": None, "envelope_reason": UNKNOWN_REASON}
    if reason == UNKNOWN_REASON:
        return {"inside_envelope": None, "envelope_reason": reason}
    return {"inside_envelope": inside, "envelope_reason": reason or None}


def point_record(p: dict) -> dict:
    """One point's record from plain values (keys as in :func:`trim_record`'s source)."""
    has = p["status"] in EQUILIBRIUM_STATUSES
    record = {
        "aircraft": p["aircraft"],
        "altitude_m": _num(p["altitude"]),
        "mach": _num(p["mach"]),
        "va_mps": _num(p["va"]),
        "static_margin": _num(p["static_margin"]),
        "mass_coeff": _num(p["mass_coeff"]),
        "mass_kg": _num(p["mass"]),
        "gamma_rad": _num(p["gamma"]),
        "load_factor": _num(p.get("load_factor", 1.0)),
        "pitch_rate_radps": _num(p.get("pitch_rate", 0.0)),
        "status": str(p["status"]),
        "alpha_rad": _num(p["alpha"]),
        "dphr_rad": _num(p["dphr"]),
        "dth": _num(p["dth"]),
        "alpha_deg": _num(np.rad2deg(p["alpha"])),
        "dphr_deg": _num(np.rad2deg(p["dphr"])),
        "cl": _num(p["cl"]),
        "state": _list(p["state"]) if has else None,
        "control": _list(p["control"]) if has else None,
        "residual": _num(p["residual"]),
        "max_trimmed_lift_ratio": _num(p["max_trimmed_lift_ratio"]),
        "alpha_max_rad": _num(p["alpha_max"]),
    }
    record.update(envelope_fields(p))
    if "eigenvalues" in p:
        record["eigenvalues"] = eigen_list(p["eigenvalues"]) if has else None
        for key in ("short_period", "phugoid"):
            record[key] = mode_fields(**p[key]) if has else None
    return record


def _trim_values(tr: TrimResult) -> dict:
    cfg = tr.configuration
    return {
        "aircraft": tr.aircraft.name if tr.aircraft else None,
        "aircraft_object": tr.aircraft,
        "altitude": tr.altitude,
        "mach": tr.mach,
        "va": tr.va,
        "static_margin": cfg.static_margin,
        "mass_coeff": cfg.mass_coeff,
        "mass": cfg.mass,
        "gamma": tr.gamma,
        "load_factor": tr.load_factor,
        "pitch_rate": tr.pitch_rate,
        "status": tr.status,
        "alpha": tr.alpha,
        "dphr": tr.dphr,
        "dth": tr.dth,
        "cl": tr.cl,
        "state": tr.state,
        "control": tr.control,
        "residual": tr.residual,
        "max_trimmed_lift_ratio": tr.max_trimmed_lift_ratio,
        "alpha_max": tr.alpha_max,
    }


def trim_record(tr: TrimResult) -> dict:
    """The ``flightdyn trim --json`` document of a single-point trim."""
    return point_record(_trim_values(tr))


def modes_record(tr: TrimResult, lin: LinearModel, md: ModeTable, *, matrices: bool = True,
                 md5: ModeTable | None = None) -> dict:
    """The ``flightdyn modes --json`` document: trim fields, A, B, eigenvalues and both modes.

    With ``md5`` (the modes of A5, with altitude) the record also has ``"phugoid_a5"``.
    """
    values = _trim_values(tr)
    values["eigenvalues"] = md.eigenvalues
    for key, mode in (("short_period", md.short_period), ("phugoid", md.phugoid)):
        values[key] = {k: getattr(mode, k) for k in ("eigenvalue",) + _MODE_KEYS + ("oscillatory",)}
    record = point_record(values)
    if md5 is not None:
        m = md5.phugoid
        record["phugoid_a5"] = (mode_fields(m.eigenvalue, m.wn, m.zeta, m.period, m.t_half, m.t_double, m.oscillatory)
                                if record["state"] is not None else None)
    if matrices:
        has = record["state"] is not None
        record["A"] = [_list(row) for row in lin.A] if has else None
        record["B"] = [_list(row) for row in lin.B] if has else None
    return record


def grid_records(ds: "xarray.Dataset") -> list[dict]:
    """One modes record (without A, B) per point of a :func:`~flightdyn.trim_grid` dataset."""
    from flightdyn.analysis.grid import DIMS  # lazy: grid imports xarray, which `flightdyn trim` never needs

    flat = ds.stack(point=DIMS)
    arr = {name: np.asarray(flat[name].transpose("point", ...)) for name in flat.data_vars}
    index = flat.indexes["point"]
    gamma = ds.attrs.get("gamma_rad", 0.0)
    records = []
    for i, (aircraft, altitude, mach, ms, km) in enumerate(index):
        eigs = arr["eigenvalues"][i]
        values = {
            "aircraft": aircraft, "altitude": altitude, "mach": mach, "static_margin": ms, "mass_coeff": km,
            "va": arr["va"][i], "mass": arr["mass"][i], "gamma": gamma, "status": arr["status"][i],
            "alpha": arr["alpha"][i], "dphr": arr["dphr"][i], "dth": arr["dth"][i], "cl": arr["cl"][i],
            "state": [0.0, altitude, arr["va"][i], arr["alpha"][i], arr["alpha"][i] + gamma, 0.0],
            "control": [arr["dphr"][i], arr["dth"][i]], "residual": arr["residual"][i],
            "max_trimmed_lift_ratio": arr["max_trimmed_lift_ratio"][i], "alpha_max": arr["alpha_max"][i],
            "eigenvalues": eigs,
        }
        if "envelope_code" in arr:
            values["envelope_code"] = arr["envelope_code"][i]
        for key, prefix in (("short_period", "sp"), ("phugoid", "ph")):
            values[key] = {k: arr[f"{prefix}_{k}"][i] for k in ("eigenvalue",) + _MODE_KEYS + ("oscillatory",)}
        records.append(point_record(values))
    return records


def aircraft_record(ac) -> dict:
    """One aircraft of tables 1-3 as the JSON record of ``flightdyn aircraft --json`` and ``/api/aircraft`` (SI).

    Examples
    --------
    >>> from flightdyn.model.registry import get_aircraft
    >>> aircraft_record(get_aircraft("A320"))["wing_area_m2"]
    122.44
    """
    return {"name": ac.name, "full_name": ac.full_name, "team": ac.team, "engine": ac.engine,
            "engine_count": ac.engine_count, "f0_total_n": ac.max_thrust, "aspect_ratio": ac.aspect_ratio,
            "tail_aspect_ratio": ac.tail_aspect_ratio, "wing_area_m2": ac.wing_area, "tail_area_m2": ac.tail_area,
            "mean_chord_m": ac.mean_chord, "fuselage_length_m": ac.fuselage_length, "mtow_kg": ac.mtow,
            "owe_kg": ac.owe}
