"""State equations f(x, u) of the longitudinal model, eq. (3)/(14) of the seed.

State ``x = [x_G, h_G, V_a, α, θ, q]`` and input ``u = [δ_PHR, δ_th]`` (6)/(16), on the last
axis: ``x`` has shape ``(..., 6)``, ``u`` shape ``(..., 2)``, and the configuration's fields
broadcast against the leading shape. Pure and batched; complex inputs are accepted so that
complex-step Jacobians are exact. The equations are those of :func:`flightdyn.model.equations.derivative`.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from flightdyn.model import equations as eq
from flightdyn.model.aircraft import Configuration

STATE_NAMES = ("x_G", "h_G", "V_a", "alpha", "theta", "q")
STATE_UNITS = ("m", "m", "m/s", "rad", "rad", "rad/s")
INPUT_NAMES = ("dphr", "dth")
INPUT_UNITS = ("rad", "1")

#: The glossary: every name the code gives a quantity -> (seed symbol, SI unit, meaning). Inside the
#: library values are SI and angles radians; at the edges (CLI, JSON, web) a name carries its unit
#: when it is not SI or could be doubted: ``altitude_m``, ``va_mps``, ``speed_kt``, ``bank_deg``.
GLOSSARY: dict[str, tuple[str, str, str]] = {
    # states x (6)/(16), in this order
    "x_G": ("x_G", "m", "horizontal distance flown"),
    "h_G": ("h_G", "m", "altitude (an argument: altitude)"),
    "V_a": ("V_a", "m/s", "true airspeed (a variable: va; the level-turn API's speed is the same V_a)"),
    "alpha": ("α", "rad", "angle of attack"),
    "theta": ("θ", "rad", "pitch attitude"),
    "q": ("q", "rad/s", "pitch rate"),
    # controls u
    "dphr": ("δ_PHR", "rad", "trimmable horizontal stabiliser (PHR) deflection"),
    "dth": ("δ_th", "1", "throttle, 0 (idle) to 1 (full thrust), eq. (22)"),
    # flight condition
    "altitude": ("h", "m", "pressure altitude of the ISA (eqs. (18)-(20))"),
    "va": ("V_a", "m/s", "true airspeed"),
    "mach": ("M", "1", "Mach number V_a / a(h)"),
    "gamma": ("γ", "rad", "flight-path angle θ - α"),
    "static_margin": ("m_s", "1", "static margin in mean chords, eq. (78)"),
    "mass_coeff": ("k_m", "1", "mass coefficient between empty (0) and maximum (1) mass, eq. (8)"),
    "load_factor": ("n", "1", "lift over weight, L / (m g)"),
    # level turn (seed 001)
    "bank": ("φ", "rad", "bank angle"),
    "radius": ("R", "m", "turn radius V_a² / (g tan φ)"),
    "rate": ("ω", "rad/s", "rate of turn g tan φ / V_a"),
    "half_turn_time": ("t_180", "s", "time to turn through 180 deg, π / ω"),
    # modes
    "wn": ("ω_n", "rad/s", "natural frequency of a mode"),
    "zeta": ("ζ", "1", "damping ratio of a mode"),
    "n_alpha": ("n_α", "1/rad", "load factor per angle of attack, MIL-F-8785C"),
}

#: Indices of the four-state model [V_a, α, θ, q] (A4, B4 of session 2, Q5).
IDX4 = (2, 3, 4, 5)
#: Indices of the five-state model [h_G, V_a, α, θ, q] that keeps the density gradient (SPEC 8).
IDX5 = (1, 2, 3, 4, 5)


class Forces(NamedTuple):
    """Forces (N) and pitching moment (N m) at a state, eqs. (4), (5), (24)."""

    lift: np.ndarray
    drag: np.ndarray
    thrust: np.ndarray
    moment: np.ndarray
    density: np.ndarray
    mach: np.ndarray


def forces(x, u, cfg: Configuration, delta_el=0.0) -> Forces:
    """L, D, F and M at state ``x`` and input ``u`` — eqs. (4), (5), (24), (59), (71), (75)."""
    h, va, alpha, q = x[..., 1], x[..., 2], x[..., 3], x[..., 5]
    dphr, dth = u[..., 0], u[..., 1]
    p = eq.params(cfg)
    rho = eq.density(h)
    mach = va / eq.speed_of_sound(h)
    qbar_s = 0.5 * rho * va * va * cfg.wing_area
    lift = qbar_s * eq.lift_coefficient(alpha, dphr, q, va, p)
    drag = qbar_s * eq.drag_coefficient(alpha, dphr, q, va, p)
    moment = qbar_s * cfg.mean_chord * eq.pitch_moment_coefficient(alpha, dphr, q, va, p, delta_el)
    return Forces(lift, drag, eq.thrust(rho, mach, dth, cfg.max_thrust), moment, rho, mach)


def state_derivative(x, u, cfg: Configuration, delta_el=0.0):
    """ẋ = f(x, u), eq. (3)/(14).

    Parameters
    ----------
    x : array_like, shape (..., 6)
        [x_G (m), h_G (m), V_a (m/s), α (rad), θ (rad), q (rad/s)].
    u : array_like, shape (..., 2)
        [δ_PHR (rad), δ_th (1)].
    cfg : Configuration
        Coefficients of the aircraft at (m_s, k_m); fields broadcast with ``x[..., 0]``.
    delta_el : array_like, optional
        Elevator deflection, rad (0 in the seed).

    Returns
    -------
    ndarray, shape (..., 6)
        ẋ in SI units.

    References
    ----------
    Seed 000, eq. (3): ẋ_G = V_a cos γ, ḣ_G = V_a sin γ, V̇_a = (F cos α − D)/m − g sin γ,
    α̇ = q − (L + F sin α)/(m V_a) + g cos γ / V_a, θ̇ = q, q̇ = M / I_yy, with γ = θ − α (2).
    """
    x = np.asarray(x)
    u = np.asarray(u)
    f = eq.derivative(x[..., 1], x[..., 2], x[..., 3], x[..., 4], x[..., 5], u[..., 0], u[..., 1], eq.params(cfg),
                      delta_el)
    shape = np.broadcast_shapes(*(np.shape(v) for v in f))
    return np.stack([np.broadcast_to(v, shape) for v in f], axis=-1)
