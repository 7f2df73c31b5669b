"""Lanchester's phugoid and the two-state short period beside the exact modes of the seed model.

- Lanchester (1908): constant α, constant energy, lift ∝ V²: ω_p = √2 g / V, so
  T_p = π √2 V / g, and ζ_p ≈ 1 / (√2 L/D).
- With the density gradient (lift ∝ ρ V² at constant α, ρ'/ρ from the ISA (21)): the same energy
  argument gives ḧ = g (ρ'/ρ − 2 g / V²) Δh, so ω_p² = 2 g² / V² − g ρ'/ρ (ρ' < 0: a shorter period).
  The exact counterpart is the phugoid of A5 (SPEC decision 8).
- Short period, two states [α, q] of A4 (V and θ frozen): ω_sp² = det A_αq, ζ_sp = −tr A_αq / (2 ω_sp).

Everything is batched over a trim grid.
"""

from __future__ import annotations

import numpy as np

from flightdyn.model.aircraft import require_aircraft
from flightdyn.model.atmosphere import DENSITY_EXPONENT
from flightdyn.core.constants import G0, T0, T_H
from flightdyn.core.status import Status


def density_gradient(altitude):
    """(1/ρ) dρ/dh of the ISA troposphere, 1/m: DENSITY_EXPONENT T_h / T (eq. (21)).

    Examples
    --------
    >>> round(float(density_gradient(0.0)) * 1e4, 3)
    -0.96
    """
    h = np.asarray(altitude, dtype=float)
    return DENSITY_EXPONENT * T_H / (T0 + T_H * h)


def lanchester_period(va, *, g: float = G0):
    """Lanchester's phugoid period T = π √2 V / g, s.

    Parameters
    ----------
    va : float or array_like
        True airspeed, m/s.
    g : float, optional
        m/s².

    Returns
    -------
    ndarray

    References
    ----------
    F. W. Lanchester, *Aerodonetics*, 1908.

    Examples
    --------
    >>> round(float(lanchester_period(200.0)), 3)
    90.61
    """
    return np.pi * np.sqrt(2.0) * np.asarray(va, dtype=float) / g


def lanchester_period_density(va, altitude, *, g: float = G0):
    """Phugoid period with the density gradient: ω² = 2 g²/V² − g ρ'/ρ, T = 2π/ω, s.

    Parameters
    ----------
    va : float or array_like
        True airspeed, m/s.
    altitude : float or array_like
        m (ISA troposphere).
    g : float, optional
        m/s².

    Returns
    -------
    ndarray

    Examples
    --------
    >>> bool(lanchester_period_density(200.0, 8000.0) < lanchester_period(200.0))
    True
    """
    v = np.asarray(va, dtype=float)
    omega2 = 2.0 * g * g / (v * v) - g * density_gradient(altitude)
    return 2.0 * np.pi / np.sqrt(omega2)


def lanchester_damping(lift_to_drag):
    """ζ_p ≈ 1 / (√2 L/D).

    Examples
    --------
    >>> round(float(lanchester_damping(1 / np.sqrt(2))), 6)
    1.0
    """
    return 1.0 / (np.sqrt(2.0) * np.asarray(lift_to_drag, dtype=float))


def short_period_two_state(a4):
    """ω_n (rad/s) and ζ of the [α, q] block of A4 (states [V_a, α, θ, q]), batched.

    Parameters
    ----------
    a4 : array_like, shape (..., 4, 4)

    Returns
    -------
    wn, zeta : ndarray

    Examples
    --------
    >>> a = np.zeros((4, 4)); a[1, 1], a[1, 3], a[3, 1], a[3, 3] = -1.0, 1.0, -4.0, -1.0
    >>> [round(float(x), 6) for x in short_period_two_state(a)]
    [2.236068, 0.447214]
    """
    a = np.asarray(a4, dtype=float)
    za, zq, ma, mq = a[..., 1, 1], a[..., 1, 3], a[..., 3, 1], a[..., 3, 3]
    det = za * mq - zq * ma
    wn = np.sqrt(np.where(det > 0, det, np.nan))
    return wn, -(za + mq) / (2.0 * wn)


def approximation_table(aircraft, *, static_margin: float = 0.2, mass_coeff: float = 0.5, altitude=None, mach=None):
    """Exact and approximate modes on the seed's grid (points with an equilibrium).

    Parameters
    ----------
    aircraft : Aircraft or str
    static_margin, mass_coeff : float, optional
    altitude, mach : sequence of float, optional
        Default: the seed's grid.

    Returns
    -------
    pandas.DataFrame
        One row a point: ``altitude_m``, ``mach``, ``va_mps``, ``inside_envelope``, the exact
        ``ph_period_a4_s``, ``ph_period_a5_s``, ``lanchester_s``, ``lanchester_density_s``,
        ``ph_zeta_a4``, ``lanchester_zeta``, ``sp_wn_radps``, ``sp_wn_2state_radps``,
        ``sp_zeta``, ``sp_zeta_2state``.

    References
    ----------
    Seed 000 §5 (A4); SPEC decision 8; Lanchester 1908.
    """
    import pandas as pd

    from flightdyn.analysis.grid import trim_grid

    ds = trim_grid(aircraft, altitude=altitude, mach=mach, static_margin=[static_margin], mass_coeff=[mass_coeff],
                   include_matrices=True, altitude_mode=True)
    flat = ds.isel(aircraft=0, static_margin=0, mass_coeff=0)
    hh, mm = np.meshgrid(flat.altitude.values, flat.mach.values, indexing="ij")
    a4 = flat.A.values[..., 2:, 2:]
    wn2, z2 = short_period_two_state(np.nan_to_num(a4))
    va = flat.va.values
    alpha = flat.alpha.values
    # L/D at the trim: level flight, L = m g cos … ≈ weight; D = F cos α, so L/D = C_L/C_D
    from flightdyn.model.aerodynamics import drag_coefficient
    from flightdyn.model.aircraft import configure

    cfg = configure(require_aircraft(aircraft), static_margin=static_margin,
                    mass_coeff=mass_coeff)
    cd = drag_coefficient(alpha, flat.dphr.values, 0.0, va, cfg)
    has = np.isin(flat.status.values, (Status.OK, Status.THRUST_LIMITED))
    frame = pd.DataFrame({
        "altitude_m": hh.ravel(), "mach": mm.ravel(), "va_mps": va.ravel(), "status": flat.status.values.ravel(),
        "inside_envelope": flat.inside_envelope.values.ravel(),
        "ph_period_a4_s": flat.ph_period.values.ravel(), "ph_period_a5_s": flat.ph5_period.values.ravel(),
        "lanchester_s": lanchester_period(va).ravel(), "lanchester_density_s": lanchester_period_density(va, hh).ravel(),
        "ph_zeta_a4": flat.ph_zeta.values.ravel(), "lanchester_zeta": lanchester_damping(flat.cl.values / cd).ravel(),
        "sp_wn_radps": flat.sp_wn.values.ravel(), "sp_wn_2state_radps": wn2.ravel(),
        "sp_zeta": flat.sp_zeta.values.ravel(), "sp_zeta_2state": z2.ravel(),
    })
    return frame[has.ravel()].reset_index(drop=True)


def approximation_summary(frame) -> dict:
    """Median and range of approximate / exact over the rows of :func:`approximation_table`.

    Returns
    -------
    dict
        ``lanchester_vs_a4``, ``lanchester_vs_a5``, ``lanchester_density_vs_a5``,
        ``lanchester_zeta_vs_a4``, ``sp_wn_2state``, ``sp_zeta_2state``: each
        ``{"median", "min", "max"}`` of the ratio.
    """
    pairs = {"lanchester_vs_a4": ("lanchester_s", "ph_period_a4_s"),
             "lanchester_vs_a5": ("lanchester_s", "ph_period_a5_s"),
             "lanchester_density_vs_a5": ("lanchester_density_s", "ph_period_a5_s"),
             "lanchester_zeta_vs_a4": ("lanchester_zeta", "ph_zeta_a4"),
             "sp_wn_2state": ("sp_wn_2state_radps", "sp_wn_radps"),
             "sp_zeta_2state": ("sp_zeta_2state", "sp_zeta")}
    out = {}
    for key, (approx, exact) in pairs.items():
        r = (frame[approx] / frame[exact]).to_numpy(dtype=float)
        r = r[np.isfinite(r)]
        out[key] = ({"median": float(np.median(r)), "min": float(r.min()), "max": float(r.max())} if r.size
                    else {"median": None, "min": None, "max": None})
    return out
