"""The model equations, written once: eqs. (3), (18)–(24), (59)–(80) of the seed as plain functions.

This module is the single source of the longitudinal model. Every function is written with
arithmetic operators and ``np.sqrt``/``np.sin``/``np.cos``/``np.tan`` only, so that the same
source is, unchanged:

- a broadcasting array function (numpy evaluates it on arrays of any shape, real or complex:
  complex-step derivatives are exact) — the public API of :mod:`flightdyn.model.aerodynamics`,
  :mod:`~flightdyn.model.dynamics`, :mod:`~flightdyn.model.propulsion` and
  :mod:`~flightdyn.model.atmosphere` calls these functions with the configuration's fields;
- a scalar function that numba compiles (no allocation, floats or complex in, floats or complex
  out) — :mod:`flightdyn.analysis.kernel` registers every function of this module with numba and
  builds the compiled trim-grid kernel on them; a compiled integrator calls :func:`derivative`.

This module does not import numba (single-point commands stay fast to start). A change of the
model (say, a different thrust law) is made here, once: the array API, the trim residuals, the
Jacobians and the compiled kernels all follow.

The coefficients of a configuration travel as one indexable ``p`` (a tuple of arrays on the
array path, a float64 row in the compiled kernel), indexed by the constants of :data:`PARAMS`.
``|α − α0|^N`` of the stall term (59) is written ``((α − α0)²)^(N/2)``: the same for real α, and
complex-analytic.
"""

from __future__ import annotations

import numpy as np

from flightdyn.core.constants import (
    ALPHA0, C_D0, C_LTQ, C_M0, C_MEL, C_STALL, DEPSILON_DALPHA, G0, KAPPA, N_STALL, R_S, RHO0, T0, T_H,
    THRUST_DENSITY_EXPONENT,
)

#: Density exponent of eq. (21): ρ/ρ0 = (T/T0)^(−g/(R_s T_h) − 1).
DENSITY_EXPONENT = -G0 / (R_S * T_H) - 1.0
#: Stall factor C_stall (180/π)^N of eq. (59), per rad^N.
STALL_FACTOR = C_STALL * (180.0 / np.pi) ** N_STALL

#: Coefficients of a configuration, in the order of ``p`` (names of :class:`~flightdyn.model.aircraft.Configuration`).
PARAMS = ("mass", "inertia", "max_thrust", "wing_area", "mean_chord", "aspect_ratio", "tail_aspect_ratio",
          "area_ratio", "tail_arm", "cl_w_alpha", "cl_t_alpha", "cl0", "cl_alpha", "cl_dphr", "cl_q",
          "cm_alpha", "cm_dphr", "cm_q")
(MASS, INERTIA, MAX_THRUST, WING_AREA, MEAN_CHORD, ASPECT_RATIO, TAIL_ASPECT_RATIO, AREA_RATIO, TAIL_ARM,
 CL_W_ALPHA, CL_T_ALPHA, CL0, CL_ALPHA, CL_DPHR, CL_Q, CM_ALPHA, CM_DPHR, CM_Q) = range(len(PARAMS))


def params(cfg) -> tuple:
    """The coefficients ``p`` of a :class:`~flightdyn.model.aircraft.Configuration`, in :data:`PARAMS` order."""
    return tuple(getattr(cfg, name) for name in PARAMS)


# --- ISA troposphere, eqs. (18)–(23) --------------------------------------------------------

def temperature(h):
    """T = T0 + T_h h, K, eq. (18)."""
    return T0 + T_H * h


def density(h):
    """ρ = ρ0 (T/T0)^(−g/(R_s T_h) − 1), kg/m³, eq. (21)."""
    return RHO0 * (1.0 + T_H / T0 * h) ** DENSITY_EXPONENT


def speed_of_sound(h):
    """a = √(κ R_s T), m/s, eq. (23)."""
    return np.sqrt(KAPPA * R_S * temperature(h))


# --- Thrust, eq. (24) ------------------------------------------------------------------------

def thrust_lapse(rho, mach):
    """F_max / F_0 = (ρ/ρ0)^0.6 (0.568 + 0.25 (1.2 − M)³), eq. (24) (Mattingly, high bypass)."""
    return (rho / RHO0) ** THRUST_DENSITY_EXPONENT * (0.568 + 0.25 * (1.2 - mach) ** 3)


def thrust(rho, mach, dth, max_thrust):
    """F = F_0 · lapse(ρ, M) · δ_th, N, eq. (24) (linear in δ_th: the trim relies on it)."""
    return max_thrust * thrust_lapse(rho, mach) * dth


# --- Aerodynamic coefficients, eqs. (59)–(80) --------------------------------------------------

def stall_term(alpha):
    """C_stall (180/π)^N |α − α0|^N of eq. (59), with (68)."""
    x = alpha - ALPHA0
    return STALL_FACTOR * (x * x) ** (N_STALL / 2.0)


def lift_peak_alpha(trimmed_slope):
    """α of the peak of C_L = c0 + c1 α − stall(α), the stall law (59) inverted: α0 + (c1 / (k N))^(1/(N−1)).

    ``trimmed_slope`` is c1 (per rad), the slope of the linear part; α0 where c1 <= 0.
    """
    c1 = 0.5 * (trimmed_slope + abs(trimmed_slope))  # max(c1, 0), for arrays and scalars alike
    return ALPHA0 + (c1 / (STALL_FACTOR * N_STALL)) ** (1.0 / (N_STALL - 1.0))


def tail_incidence(alpha, dphr, q, va, p):
    """α_t = α − dε/dα (α − α0) + δ_PHR + C_Ltq q l_t / V_a, eqs. (70), (74)."""
    return alpha - DEPSILON_DALPHA * (alpha - ALPHA0) + dphr + C_LTQ * q * p[TAIL_ARM] / va


def lift_coefficient(alpha, dphr, q, va, p):
    """C_L = C_L0 + C_Lα α + C_Lδ δ_PHR + C_Lq q/V_a − stall, eq. (59)."""
    return p[CL0] + p[CL_ALPHA] * alpha + p[CL_DPHR] * dphr + p[CL_Q] * q / va - stall_term(alpha)


def drag_coefficient(alpha, dphr, q, va, p):
    """C_D = C_D0 + C_Lw²/(π λ) + (S_t/S) C_Lt²/(π λ_t) + (S_t/S) C_Lt C_Lw/(π λ), eqs. (69)–(74)."""
    clw = p[CL_W_ALPHA] * (alpha - ALPHA0)
    clt = p[CL_T_ALPHA] * tail_incidence(alpha, dphr, q, va, p)
    ratio = p[AREA_RATIO]
    induced = (clw * clw / (np.pi * p[ASPECT_RATIO]) + ratio * clt * clt / (np.pi * p[TAIL_ASPECT_RATIO])
               + ratio * clt * clw / (np.pi * p[ASPECT_RATIO]))
    return C_D0 + induced


def pitch_moment_coefficient(alpha, dphr, q, va, p, delta_el):
    """C_m = C_m0 + C_mα (α − α0) + C_mδ δ_PHR + C_mq q l_t / V_a + C_mel δ_el, eq. (75)."""
    return (C_M0 + p[CM_ALPHA] * (alpha - ALPHA0) + p[CM_DPHR] * dphr + p[CM_Q] * q * p[TAIL_ARM] / va
            + C_MEL * delta_el)


def trim_dphr(alpha, q, va, p, delta_el):
    """δ_PHRe making C_m = 0 at (α, q, V_a): eq. (75) is linear in δ_PHR, so δ = −C_m(δ=0)/C_mδ."""
    return -pitch_moment_coefficient(alpha, 0.0, q, va, p, delta_el) / p[CM_DPHR]


# --- State equations, eq. (3) ----------------------------------------------------------------

def derivative(h, va, alpha, theta, q, dphr, dth, p, delta_el):
    """ẋ = f(x, u) of eq. (3), component by component: (ẋ_G, ḣ_G, V̇_a, α̇, θ̇, q̇).

    ẋ_G = V_a cos γ, ḣ_G = V_a sin γ, V̇_a = (F cos α − D)/m − g sin γ,
    α̇ = q − (L + F sin α)/(m V_a) + g cos γ / V_a, θ̇ = q, q̇ = M / I_yy, γ = θ − α (2);
    L, D, M = ½ ρ V_a² S (C_L, C_D, c̄ C_m) (4), (5) and F of (24). x_G does not enter f.
    """
    rho = density(h)
    mach = va / speed_of_sound(h)
    qbar_s = 0.5 * rho * va * va * p[WING_AREA]
    lift = qbar_s * lift_coefficient(alpha, dphr, q, va, p)
    drag = qbar_s * drag_coefficient(alpha, dphr, q, va, p)
    moment = qbar_s * p[MEAN_CHORD] * pitch_moment_coefficient(alpha, dphr, q, va, p, delta_el)
    force = thrust(rho, mach, dth, p[MAX_THRUST])
    gamma = theta - alpha
    m = p[MASS]
    cos_g, sin_g = np.cos(gamma), np.sin(gamma)
    return (va * cos_g, va * sin_g,
            (force * np.cos(alpha) - drag) / m - G0 * sin_g,
            q - (lift + force * np.sin(alpha)) / (m * va) + G0 / va * cos_g,
            q,
            moment / p[INERTIA])


# --- Trim balances (SPEC decision 4) -----------------------------------------------------------

def trimmed_excess(alpha, rho, va, gamma, load_factor, q, p):
    """Lift excess E(α) = L + F sin α − n m g cos γ (N) with q̇ = 0 and V̇ = 0 solved in closed form.

    δ_PHR = δ_PHRe(α) (:func:`trim_dphr`) and F = (D + m g sin γ)/cos α; returns
    (E, δ_PHRe, F, C_L). With complex α, Im E / h is dE/dα (complex step).
    """
    dphr = trim_dphr(alpha, q, va, p, 0.0)
    qbar_s = 0.5 * rho * va * va * p[WING_AREA]
    cl = lift_coefficient(alpha, dphr, q, va, p)
    weight = p[MASS] * G0
    force = (qbar_s * drag_coefficient(alpha, dphr, q, va, p) + weight * np.sin(gamma)) / np.cos(alpha)
    excess = qbar_s * cl + force * np.sin(alpha) - load_factor * weight * np.cos(gamma)
    return excess, dphr, force, cl


def trim_throttle(force, rho, mach, p):
    """δ_th giving the thrust ``force`` (N): F is linear in δ_th, eq. (24)."""
    return force / thrust(rho, mach, 1.0, p[MAX_THRUST])


def trim_residual(h, va, alpha, theta, q, dphr, dth, load_factor, p):
    """Residual of the trim equations (V̇_a, lift balance, q̇), SI.

    For n = 1, q = 0 this is [V̇_a, α̇, q̇] of eq. (3); for a turn trim (n, q) the second
    component is α̇ − q + (n − 1) g cos γ / V_a, zero when L + F sin α = n m g cos γ.
    """
    f = derivative(h, va, alpha, theta, q, dphr, dth, p, 0.0)
    return f[2], f[3] - q + (load_factor - 1.0) * G0 * np.cos(theta - alpha) / va, f[5]
