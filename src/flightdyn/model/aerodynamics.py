"""Aerodynamic coefficients C_L, C_D, C_m — eqs. (59)–(80) of the seed, term for term.

The equations themselves live once in :mod:`flightdyn.model.equations`; these are their
array API with a :class:`~flightdyn.model.aircraft.Configuration`. Every function broadcasts over arrays of any shape (the configuration's fields included) and
accepts complex values, so that complex-step derivatives are exact. ``|α − α0|^N`` of the stall
term (59) is written ``((α − α0)²)^(N/2)``, which is the same for real α and keeps the
derivative under a complex step.
"""

from __future__ import annotations

from flightdyn.model import equations as eq
from flightdyn.model.aircraft import Configuration
from flightdyn.core.constants import ALPHA0


def stall_term(alpha):
    """Stall decrement C_stall (180/π)^N |α − α0|^N of eq. (59), with (68)."""
    return eq.stall_term(alpha)


def tail_incidence(alpha, dphr, q, va, cfg: Configuration):
    """Tail angle of attack α_t = α − ε + δ_PHR + C_Ltq q l_t / V_a, ε = dε/dα (α − α0), eq. (70)/(74)."""
    return eq.tail_incidence(alpha, dphr, q, va, eq.params(cfg))


def lift_coefficient(alpha, dphr, q, va, cfg: Configuration):
    """C_L = C_L0 + C_Lα α + C_Lδ δ_PHR + C_Lq q/V_a − stall, eq. (59).

    Parameters
    ----------
    alpha : array_like
        Angle of attack α, rad.
    dphr : array_like
        Trimmable horizontal stabiliser deflection δ_PHR, rad.
    q : array_like
        Pitch rate, rad/s.
    va : array_like
        True airspeed V_a, m/s.
    cfg : Configuration
    """
    return eq.lift_coefficient(alpha, dphr, q, va, eq.params(cfg))


def wing_lift_coefficient(alpha, cfg: Configuration):
    """Wing-body lift C_Lw = C_Lwα (α − α0), eq. (69)/(74) (no stall term, as in (74))."""
    return cfg.cl_w_alpha * (alpha - ALPHA0)


def tail_lift_coefficient(alpha, dphr, q, va, cfg: Configuration):
    """Tail lift C_Lt = C_Ltα α_t, eq. (74)."""
    return cfg.cl_t_alpha * tail_incidence(alpha, dphr, q, va, cfg)


def drag_coefficient(alpha, dphr, q, va, cfg: Configuration):
    """C_D = C_D0 + C_Di, eqs. (71)–(74).

    C_Di = C_Lw²/(π λ) + (S_t/S) C_Lt²/(π λ_t) + (S_t/S) C_Lt C_Lw/(π λ).
    """
    return eq.drag_coefficient(alpha, dphr, q, va, eq.params(cfg))


def pitch_moment_coefficient(alpha, dphr, q, va, cfg: Configuration, delta_el=0.0):
    """C_m = C_m0 + C_mα (α − α0) + C_mδ δ_PHR + C_mq q l_t / V_a + C_mel δ_el, eq. (75).

    ``delta_el`` (elevator, rad) is zero throughout the seed (§7.9, SPEC decision 5).
    """
    return eq.pitch_moment_coefficient(alpha, dphr, q, va, eq.params(cfg), delta_el)


def trim_dphr(alpha, q, va, cfg: Configuration, delta_el=0.0):
    """δ_PHRe that makes C_m = 0 at (α, q, V_a): eq. (75) solved for δ_PHR (session 1, Q4)."""
    return eq.trim_dphr(alpha, q, va, eq.params(cfg), delta_el)
