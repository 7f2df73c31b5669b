"""Record ``phr_limited_numpy.npz``: the outputs of the numpy ``simulate_phr_limited`` (issue 23, item 2).

Run once, on the commit that still has the numpy integrator (``qualities/phr_limits.py``):
``python tests/data/record_phr_limited.py``. ``tests/test_phr_limits.py`` compares the compiled
integrator with these outputs (1e-9 relative). Each case stores its inputs (trim points, gains,
initial deviations, limits, time grid) beside the outputs.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

import flightdyn as fd
from flightdyn.qualities.control_design import design_phr_feedback
from flightdyn.qualities.phr_limits import A320_THS_LIMITS, A320_THS_RATE_ONLY, PhrLimits, simulate_phr_limited
from flightdyn.qualities.robustness import gain_schedule
from flightdyn.simulation.trajectory import wind_shear_deviation
from flightdyn.simulation.trims import concat_trims

OUT = Path(__file__).with_name("phr_limited_numpy.npz")
FAILING = {"altitude": 10000.0, "mach": 0.6, "static_margin": 1.0, "mass_coeff": 1.0}
DEMO = {"altitude": 8000.0, "mach": 0.7, "static_margin": 0.2, "mass_coeff": 1.0}


def points(aircraft, pts):
    keys = ("altitude", "mach", "static_margin", "mass_coeff")
    return np.array(aircraft), np.array([[p[k] for k in keys] for p in pts], dtype=float)


def flat_trims(names, pts):
    return concat_trims(*(fd.trim(str(a), altitude=p[0], mach=p[1], static_margin=p[2], mass_coeff=p[3])
                          for a, p in zip(names, pts)))


def cases():
    # 1. Session 3, Q5 at the failing point: one run, 240 s, the trim outside the travel (rate limit only).
    tr = fd.trim("A320", **FAILING)
    k = design_phr_feedback(tr, ph_zeta_min=0.5).K
    yield "q5", ["A320"], [FAILING], k[None], wind_shear_deviation(tr, w_h=2.0)[None], 240.0, 0.025, 40, A320_THS_RATE_ONLY
    # 2. Ten times the gain at the demo point: travel and rate saturated, every step stored.
    tr = fd.trim("A320", **DEMO)
    k = design_phr_feedback(tr, ph_zeta_min=0.5).K
    yield "saturating", ["A320"], [DEMO], 10 * k[None], wind_shear_deviation(tr)[None], 20.0, 0.025, 1, A320_THS_LIMITS
    # 3. Session 3, Q6 on a subset of the A320 grid: one gain and a gain schedule, one batch.
    sched = gain_schedule("A320", altitudes=[3000.0, 6000.0, 8000.0, 10000.0], machs=[0.4, 0.6, 0.8],
                          static_margin=DEMO["static_margin"], mass_coeff=DEMO["mass_coeff"], ph_zeta_min=0.5)
    pts = [{"altitude": h, "mach": m, "static_margin": s, "mass_coeff": c}
           for h in (3000.0, 6000.0, 10000.0) for m in (0.4, 0.6, 0.8) for s in (0.2, 1.0) for c in (0.1, 1.0)]
    names = ["A320"] * len(pts)
    tr = flat_trims(names, points(names, pts)[1])
    ok = np.isin(tr.status, ["ok", "thrust-limited"]) & np.isfinite(tr.state).all(axis=-1)
    pts = [p for p, o in zip(pts, ok) if o]
    single = np.broadcast_to(k, (len(pts), 4))
    scheduled = sched.gains([p["altitude"] for p in pts], [p["mach"] for p in pts])
    yield ("q6", ["A320"] * 2 * len(pts), pts + pts, np.concatenate([single, scheduled]),
           None, 120.0, 0.025, 400, A320_THS_LIMITS)
    # 4. Six aircraft in one batch: open loop, the design, a destabilising gain (runs that leave the
    #    domain), wide limits with a short step, and a large deviation.
    names = ["A320", "B737-800", "A319", "A321", "B737-700", "B737-300"]
    pts = [{"altitude": 6000.0, "mach": 0.6, "static_margin": 0.5, "mass_coeff": 0.5}] * len(names)
    tr = flat_trims(names, points(names, pts)[1])
    gains = np.stack([np.zeros(4), design_phr_feedback(fd.trim("A320", **pts[0]), ph_zeta_min=0.5).K,
                      -20 * design_phr_feedback(fd.trim("A320", **pts[0]), ph_zeta_min=0.5).K,
                      np.array([0.01, 2.0, 1.0, 1.0]), np.array([-0.01, -2.0, -1.0, -1.0]), np.array([0.0, 0.5, 0.0, 0.3])])
    dev = wind_shear_deviation(tr, w_h=2.0)
    dev[4:, 3] *= 10.0
    dev[5, 2] = 20.0
    yield "fleet", names, pts, gains, dev, 60.0, 0.0025, 50, PhrLimits(-0.4, 0.2, 0.1, 0.005, "test")


def main():
    arrays = {}
    for name, aircraft, pts, gains, dev, duration, dt, store_every, limits in cases():
        names, p = points(aircraft, pts)
        tr = flat_trims(names, p)
        if dev is None:
            dev = wind_shear_deviation(tr, w_h=2.0)
        run = simulate_phr_limited(tr if len(names) > 1 else fd.trim(str(names[0]), **pts[0]), feedback=gains,
                                   initial_deviation=dev, duration=duration, dt=dt, limits=limits,
                                   store_every=store_every)
        inputs = {"aircraft": names, "points": p, "feedback": gains, "initial_deviation": dev,
                  "options": np.array([duration, dt, store_every]),
                  "limits": np.array([limits.travel_min, limits.travel_max, limits.rate_max, limits.servo_time_constant]),
                  "trim_state": tr.state.reshape(-1, 6), "trim_control": tr.control.reshape(-1, 2)}
        outputs = {f: getattr(run, f) for f in ("time", "states", "dphr", "trim_outside_travel", "travel_saturated",
                                                  "rate_saturated", "time_at_rate_limit", "left_domain", "final_ratio")}
        for key, value in {**inputs, **outputs}.items():
            arrays[f"{name}/{key}"] = np.asarray(value)
        print(name, len(names), "runs:", {f: int(np.asarray(outputs[f]).sum()) for f in
                                          ("trim_outside_travel", "travel_saturated", "rate_saturated", "left_domain")},
              "rate time", float(np.nansum(run.time_at_rate_limit)))
    np.savez_compressed(OUT, **arrays)
    print(OUT, OUT.stat().st_size, "bytes")


if __name__ == "__main__":
    main()
