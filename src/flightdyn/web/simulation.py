"""The simulation routes of the explorer: ``/api/simulate`` and ``/api/feedback`` (session 3).

Wind-shear responses (SPEC decision 7), non-linear and linear, open loop or closed by the PHR
state feedback (SPEC decision 11), within the web limits (duration, samples, closed-loop poles).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from flightdyn.analysis.linear import linearize
from flightdyn.core.checks import check_range
from flightdyn.core.errors import InputError
from flightdyn.core.jsonable import finite_or_none
from flightdyn.core.status import DEFAULT_CATEGORY
from flightdyn.core.units import parse_duration, parse_float
from flightdyn.qualities.control_design import GAIN_NAMES, GAIN_UNITS, design_phr_feedback, pole_pair
from flightdyn.qualities.pole_targets import check_ph_zeta_min, check_sp_zeta
from flightdyn.qualities.handling import check_category
from flightdyn.records import eigen_list, trim_record
from flightdyn.web.conditions import (CATEGORY, DEFAULT_MODELS, DEFAULT_SAMPLES, DESIGN, DURATION_MAX, FEEDBACK, POLE_MAX_RADPS,
                         SAMPLES_MAX, SERIES, SIMULATE, SIMULATION_MODELS, WEB_RTOL, series_record, levels_doc,
                         trim_point, verdict)
from flightdyn.web.parsing import Params
from flightdyn.web.parsing import choice_parser as _choice
from flightdyn.web.parsing import flag_parser as _flag
from flightdyn.web.parsing import float_parser as _float


def _poles(text: str) -> list[complex]:
    out = []
    for part in text.split(","):
        item = part.strip().replace(" ", "").replace("i", "j")
        try:
            value = complex(item)
        except ValueError:
            raise InputError(f"malformed pole {part.strip()!r}: expected a complex number such as -0.9+1.2j") from None
        out.append(value)
    return out


def design_options(p: Params) -> dict:
    """Keyword arguments of :func:`~flightdyn.qualities.control_design.design_phr_feedback` from the request."""
    opts: dict = {"category": p.get("category", check_category, default=DEFAULT_CATEGORY)}
    poles = p.get("poles", _poles)
    sp_wn = p.get("sp_wn", _float("targets sp_wn (rad/s)"))
    sp_zeta = p.get("sp_zeta", _float("sp_zeta"))
    ph_wn = p.get("ph_wn", _float("targets ph_wn (rad/s)"))
    ph_zeta = p.get("ph_zeta", _float("targets ph_zeta"))
    ph_zeta_min = p.get("ph_zeta_min", _float("ph_zeta_min"))
    if poles is not None:
        extra = [n for n in ("sp_wn", "sp_zeta", "ph_wn", "ph_zeta", "ph_zeta_min") if p.given(n)]
        if extra:
            raise InputError(f"poles gives all four targets: remove {', '.join(extra)}")
        opts["targets"] = poles
        return opts
    if (ph_wn is None) != (ph_zeta is None):
        raise InputError("give ph_wn and ph_zeta together (the phugoid target pair), or neither", code="phugoid_pair")
    _check_targets(p, opts["category"], sp_wn, sp_zeta, ph_wn, ph_zeta, ph_zeta_min)
    targets = {}
    if sp_wn is not None:
        targets["short_period"] = (sp_wn, 0.7 if sp_zeta is None else sp_zeta)
    elif sp_zeta is not None:
        opts["sp_zeta"] = sp_zeta
    if ph_wn is not None:
        targets["phugoid"] = (ph_wn, ph_zeta)
    if ph_zeta_min is not None:
        opts["ph_zeta_min"] = ph_zeta_min
    if targets:
        opts["targets"] = targets
    return opts


def _check_targets(p: Params, category: str, sp_wn, sp_zeta, ph_wn, ph_zeta, ph_zeta_min) -> None:
    """Each typed target checked alone by the model's own check, so that its error names its box: a target pair
    (ω_n > 0; ζ ≥ 0, not 1), or the rule's short-period damping and lowest phugoid damping (Level 1 of
    ``category``)."""
    # a pair's member is checked beside a valid partner: any ω_n > 0 (1 rad/s), any ζ ≥ 0 other than 1 (0.5)
    if sp_wn is not None:
        p.checked("sp_wn", pole_pair, sp_wn, 0.5)
        if sp_zeta is not None:
            p.checked("sp_zeta", pole_pair, 1.0, sp_zeta)
    elif sp_zeta is not None:
        p.checked("sp_zeta", check_sp_zeta, category, sp_zeta)
    if ph_wn is not None:
        p.checked("ph_wn", pole_pair, ph_wn, 0.5)
        p.checked("ph_zeta", pole_pair, 1.0, ph_zeta)
    if ph_zeta_min is not None:
        p.checked("ph_zeta_min", check_ph_zeta_min, category, ph_zeta_min)


def design_doc(d) -> dict:
    """A :class:`~flightdyn.qualities.control_design.FeedbackDesign` as JSON fields."""
    t = d.targets
    return {
        "K": [float(k) for k in d.K], "gain_names": list(GAIN_NAMES), "gain_units": list(GAIN_UNITS),
        "target_poles": eigen_list(d.target_poles), "closed_loop_eigenvalues": eigen_list(d.closed_loop_eigenvalues),
        "open_loop_eigenvalues": eigen_list(d.open_loop_eigenvalues),
        "targets": {"sp_wn_radps": finite_or_none(t.sp_wn), "sp_zeta": finite_or_none(t.sp_zeta),
                    "ph_wn_radps": finite_or_none(t.ph_wn), "ph_zeta": finite_or_none(t.ph_zeta),
                    "source": t.source, "reason": t.reason},
        "category": d.category, "n_alpha": float(d.n_alpha), "placement_error": float(d.placement_error),
        "method": d.method, "level1": bool(d.level1),
        "levels_before": levels_doc(d.levels_before), "levels_after": levels_doc(d.levels_after),
        "verdict_before": verdict(d.levels_before, d.category), "verdict_after": verdict(d.levels_after, d.category),
    }


def _gains(text: str) -> list[float]:
    parts = [part for part in text.split(",") if part.strip()]
    if len(parts) != 4:
        raise InputError(f"feedback = {text[:80]!r}: give none, design, or four gains k_Va,k_alpha,k_theta,k_q")
    return [parse_float(part, "feedback gain") for part in parts]


def _models(text: str) -> tuple[str, ...]:
    parse = _choice("models", SIMULATION_MODELS)
    found = tuple(dict.fromkeys(parse(part) for part in text.split(",") if part.strip()))
    if not found:
        raise InputError(f"models is empty: use some of {', '.join(SIMULATION_MODELS)}")
    return found


def response_options(p: Params) -> dict:
    """w_h, duration and dt of a wind-shear response, checked against the web limits."""
    w_h = p.get("w_h", _float("wind-shear vertical speed W_h (m/s)"), default=2.0)
    duration = p.get("duration", parse_duration, default=240.0)
    duration = float(check_range(duration, "duration (s)", low=0.0, high=DURATION_MAX, low_open=True,
                                 hint=f"the web explorer simulates more than 0 s and at most {DURATION_MAX:g} s"))
    dt = p.get("dt", parse_duration, default=duration / DEFAULT_SAMPLES)
    dt = float(check_range(dt, "dt (s)", low=0.0, high=duration, low_open=True,
                           hint="the sample step must be positive and at most the duration"))
    if duration / dt > SAMPLES_MAX:
        raise InputError(f"dt = {dt:g} s gives {duration / dt:.3g} samples over {duration:g} s; at most "
                         f"{SAMPLES_MAX} are allowed here: use a larger dt")
    return {"w_h": w_h, "duration": duration, "dt": dt}


def run_doc(res) -> dict:
    """One :class:`~flightdyn.simulation.trajectory.SimulationResult` as JSON lists (absolute values, SI)."""
    d = res.data
    return {"model": res.model, "success": bool(res.success), "message": res.message, "event": res.event,
            "event_time_s": finite_or_none(res.event_time), "time_s": series_record(d["time"].values),
            **{name: series_record(d[name].values) for name in SERIES}}


def check_closed_loop(lin, gain) -> None:
    """Refuse a feedback gain whose closed loop the web API cannot integrate in bounded time.

    The poles of A4 − B4[:, δ_PHR] K (the linear closed loop at the trim, SPEC decision 11) must
    be finite and no faster than :data:`POLE_MAX_RADPS`: the explicit solver's step shrinks as
    1/|λ|, so a gain of 1e6 (or k_q = −1000) would take hours of CPU for a 600 s run.

    Examples
    --------
    >>> import flightdyn as fd
    >>> lin = fd.linearize(fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5))
    >>> check_closed_loop(lin, [0.0, 0.0, 0.0, 0.0])
    >>> check_closed_loop(lin, [0.0, 0.0, 0.0, -1000.0])
    Traceback (most recent call last):
    ...
    flightdyn.core.errors.InputError: feedback gains K = [0, 0, 0, -1000] give a closed-loop pole of 9.09e+03 rad/s; the web explorer integrates closed loops whose poles are at most 50 rad/s: use smaller gains
    """
    k = np.asarray(gain, dtype=float)
    poles = np.linalg.eigvals(lin.A4 - lin.B4[:, :1] @ k[None, :])
    fastest = float(np.max(np.abs(poles)))
    if not np.isfinite(fastest) or fastest > POLE_MAX_RADPS:
        shown = ", ".join(f"{v:.4g}" for v in k)
        raise InputError(f"feedback gains K = [{shown}] give a closed-loop pole of {fastest:.3g} rad/s; the web "
                         f"explorer integrates closed loops whose poles are at most {POLE_MAX_RADPS:g} rad/s: use "
                         "smaller gains")


def wind_shear_runs(tr, *, w_h: float, duration: float, dt: float, models=DEFAULT_MODELS, feedback=None) -> list[dict]:
    """The session-3 wind-shear responses of ``models`` from ``tr`` (open loop, or closed by ``feedback``).

    As :func:`flightdyn.simulation.trajectory.wind_shear`, with the non-linear runs at ``rtol`` :data:`WEB_RTOL`.
    """
    # lazy (here and below): the simulation imports scipy and xarray (about 0.7 s); these routes run
    # in the heavy workers, which import it in their warm-up, and the server process starts without it
    from flightdyn.simulation.trajectory import check_trim, simulate, simulate_linear, wind_shear_deviation

    check_trim(tr)
    deviation = wind_shear_deviation(tr, w_h=w_h)
    runs = []
    lin = None
    if feedback is not None:
        lin = linearize(tr)
        check_closed_loop(lin, feedback)
    for model in models:
        if model == "non-linear":
            res = simulate(tr, duration=duration, dt=dt, initial_deviation=deviation, feedback=feedback,
                           rtol=WEB_RTOL, dense_output=False)
        else:
            lin = lin or linearize(tr)
            res = simulate_linear(lin, duration=duration, dt=dt, initial_deviation=deviation, feedback=feedback,
                                  order=int(model[-1]))
        runs.append(run_doc(res))
    return runs


def api_simulate(raw: Mapping) -> dict:
    """The wind-shear response (SPEC decision 7) at a trim, non-linear and linear, open or closed loop."""
    from flightdyn.simulation.trajectory import check_trim  # lazy: scipy (see wind_shear_runs)

    p = Params(raw, SIMULATE, "/api/simulate")
    tr = trim_point(p)
    opts = response_options(p)
    models = p.get("models", _models, default=DEFAULT_MODELS)
    mode = p.text("feedback") or "none"
    design = None
    if mode.lower() == "none":
        gain = None
        unused = [n for n in (*CATEGORY, *DESIGN) if p.given(n)]
        if unused:
            raise InputError(f"{', '.join(unused)} apply to feedback=design only")
    elif mode.lower() == "design":
        check_trim(tr)
        design = design_phr_feedback(tr, **design_options(p))
        gain = design.K
    else:
        gain = np.array(_gains(mode))
    runs = wind_shear_runs(tr, models=models, feedback=gain, **opts)
    return {"trim": trim_record(tr), "w_h_mps": opts["w_h"], "duration_s": opts["duration"], "dt_s": opts["dt"],
            "rtol": WEB_RTOL, "feedback": None if gain is None else {"K": [float(k) for k in gain]},
            "design": None if design is None else design_doc(design), "runs": runs}


def api_feedback(raw: Mapping) -> dict:
    """The PHR state feedback at a trim (SPEC decision 11) and, by default, its closed-loop responses."""
    from flightdyn.simulation.trajectory import check_trim  # lazy: scipy (see wind_shear_runs)

    p = Params(raw, FEEDBACK, "/api/feedback")
    tr = trim_point(p)
    opts = response_options(p)
    responses = p.get("responses", _flag("responses"), default=True)
    check_trim(tr)
    design = design_phr_feedback(tr, **design_options(p))
    doc = {"trim": trim_record(tr), **design_doc(design)}
    if responses:
        open_nl = wind_shear_runs(tr, models=("non-linear",), **opts)[0]
        closed = wind_shear_runs(tr, models=("non-linear", "linear-4"), feedback=design.K, **opts)
        doc["responses"] = {"w_h_mps": opts["w_h"], "duration_s": opts["duration"], "dt_s": opts["dt"],
                            "rtol": WEB_RTOL, "open_loop": [open_nl], "closed_loop": closed}
    return doc
