"""Thrust of a high-bypass turbofan, Mattingly's law, eq. (24) of the seed (written in :mod:`flightdyn.model.equations`)."""

from __future__ import annotations

from flightdyn.model import equations as eq


def thrust_lapse(density, mach):
    """F_max / F_0 = (ρ/ρ0)^0.6 (0.568 + 0.25 (1.2 − M)³), eq. (24) with δ_th = 1.

    Examples
    --------
    >>> round(float(thrust_lapse(1.225, 0.0)), 6)
    1.0
    """
    return eq.thrust_lapse(density, mach)


def thrust(density, mach, dth, max_thrust):
    """F = F_0 (ρ/ρ0)^0.6 (0.568 + 0.25 (1.2 − M)³) δ_th in N, eq. (24).

    Parameters
    ----------
    density : array_like
        ρ(h_G), kg/m³.
    mach : array_like
        Flight Mach number.
    dth : array_like
        Throttle δ_th (0–1 in service; not clipped here).
    max_thrust : array_like
        F_0, total sea-level static thrust, N (SPEC decision 2).
    """
    return eq.thrust(density, mach, dth, max_thrust)
