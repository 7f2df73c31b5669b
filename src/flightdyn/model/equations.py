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
#
# Forward-mode derivatives are written in the function that defines each quantity: a ``*_jet``
# function returns (value, partials) and the value function is its first element, so that a change
# of the model changes the value and its partials together, in one place (tests/test_kernel.py
# checks every jet against the complex step of its value function).

def temperature(h):
    """T = T0 + T_h h, K, eq. (18)."""
    return T0 + T_H * h


def density_jet(h):
    """(ρ, dρ/dh): ρ = ρ0 (T/T0)^(−g/(R_s T_h) − 1), kg/m³, eq. (21)."""
    base = 1.0 + T_H / T0 * h
    rho = RHO0 * base ** DENSITY_EXPONENT
    return rho, RHO0 * DENSITY_EXPONENT * T_H / T0 * base ** (DENSITY_EXPONENT - 1.0)


def density(h):
    """ρ = ρ0 (T/T0)^(−g/(R_s T_h) − 1), kg/m³, eq. (21)."""
    return density_jet(h)[0]


def speed_of_sound_jet(h):
    """(a, da/dh): a = √(κ R_s T), m/s, eq. (23)."""
    a = np.sqrt(KAPPA * R_S * temperature(h))
    return a, 0.5 * KAPPA * R_S * T_H / a


def speed_of_sound(h):
    """a = √(κ R_s T), m/s, eq. (23)."""
    return speed_of_sound_jet(h)[0]


# --- Thrust, eq. (24) ------------------------------------------------------------------------

def thrust_lapse_jet(rho, mach):
    """(F_max / F_0, ∂/∂ρ, ∂/∂M): (ρ/ρ0)^0.6 (0.568 + 0.25 (1.2 − M)³), eq. (24) (Mattingly, high bypass)."""
    e = THRUST_DENSITY_EXPONENT
    dens = (rho / RHO0) ** e
    machs = 0.568 + 0.25 * (1.2 - mach) ** 3
    return dens * machs, e * dens / rho * machs, dens * (-0.75 * (1.2 - mach) ** 2)  # one power: d/dρ ρ^e = e ρ^e / ρ


def thrust_lapse(rho, mach):
    """F_max / F_0 = (ρ/ρ0)^0.6 (0.568 + 0.25 (1.2 − M)³), eq. (24) (Mattingly, high bypass)."""
    return thrust_lapse_jet(rho, mach)[0]


def thrust_jet(rho, mach, dth, max_thrust):
    """(F, ∂F/∂ρ, ∂F/∂M, ∂F/∂δ_th): F = F_0 · lapse(ρ, M) · δ_th, N, eq. (24)."""
    lapse, d_rho, d_mach = thrust_lapse_jet(rho, mach)
    return max_thrust * lapse * dth, max_thrust * d_rho * dth, max_thrust * d_mach * dth, max_thrust * lapse


def thrust(rho, mach, dth, max_thrust):
    """F = F_0 · lapse(ρ, M) · δ_th, N, eq. (24) (linear in δ_th: the trim relies on it)."""
    return thrust_jet(rho, mach, dth, max_thrust)[0]


# --- Aerodynamic coefficients, eqs. (59)–(80) --------------------------------------------------
# The jets of the coefficients give the partials with respect to (α, δ_PHR, q, V_a), in that order.

def stall_term_jet(alpha):
    """(stall, d stall/dα): C_stall (180/π)^N |α − α0|^N of eq. (59), with (68)."""
    x = alpha - ALPHA0
    x2 = x * x
    slope = x2 ** (N_STALL / 2.0 - 1.0)  # |x|^(N − 2): one power gives the term, x² |x|^(N − 2), and its slope
    return STALL_FACTOR * x2 * slope, STALL_FACTOR * N_STALL * slope * x


def stall_term(alpha):
    """C_stall (180/π)^N |α − α0|^N of eq. (59), with (68)."""
    return stall_term_jet(alpha)[0]


def lift_peak_alpha(trimmed_slope):
    """α of the peak of C_L = c0 + c1 α − stall(α), the stall law (59) inverted: α0 + (c1 / (k N))^(1/(N−1)).

    ``trimmed_slope`` is c1 (per rad), the slope of the linear part; α0 where c1 <= 0.
    """
    c1 = 0.5 * (trimmed_slope + abs(trimmed_slope))  # max(c1, 0), for arrays and scalars alike
    return ALPHA0 + (c1 / (STALL_FACTOR * N_STALL)) ** (1.0 / (N_STALL - 1.0))


def tail_incidence_jet(alpha, dphr, q, va, p):
    """(α_t, ∂α, ∂δ, ∂q, ∂V): α_t = α − dε/dα (α − α0) + δ_PHR + C_Ltq q l_t / V_a, eqs. (70), (74)."""
    k = C_LTQ * p[TAIL_ARM] / va
    return (alpha - DEPSILON_DALPHA * (alpha - ALPHA0) + dphr + C_LTQ * q * p[TAIL_ARM] / va,
            1.0 - DEPSILON_DALPHA, 1.0, k, -k * q / va)


def tail_incidence(alpha, dphr, q, va, p):
    """α_t = α − dε/dα (α − α0) + δ_PHR + C_Ltq q l_t / V_a, eqs. (70), (74)."""
    return tail_incidence_jet(alpha, dphr, q, va, p)[0]


def lift_coefficient_jet(alpha, dphr, q, va, p):
    """(C_L, ∂α, ∂δ, ∂q, ∂V): C_L = C_L0 + C_Lα α + C_Lδ δ_PHR + C_Lq q/V_a − stall, eq. (59)."""
    stall, d_stall = stall_term_jet(alpha)
    return (p[CL0] + p[CL_ALPHA] * alpha + p[CL_DPHR] * dphr + p[CL_Q] * q / va - stall,
            p[CL_ALPHA] - d_stall, p[CL_DPHR], p[CL_Q] / va, -p[CL_Q] * q / (va * va))


def lift_coefficient(alpha, dphr, q, va, p):
    """C_L = C_L0 + C_Lα α + C_Lδ δ_PHR + C_Lq q/V_a − stall, eq. (59)."""
    return lift_coefficient_jet(alpha, dphr, q, va, p)[0]


def drag_coefficient_jet(alpha, dphr, q, va, p):
    """(C_D, ∂α, ∂δ, ∂q, ∂V): C_D0 + C_Lw²/(π λ) + (S_t/S) C_Lt²/(π λ_t) + (S_t/S) C_Lt C_Lw/(π λ), eqs. (69)–(74)."""
    clw = p[CL_W_ALPHA] * (alpha - ALPHA0)
    at, at_a, at_d, at_q, at_v = tail_incidence_jet(alpha, dphr, q, va, p)
    clt = p[CL_T_ALPHA] * at
    ratio = p[AREA_RATIO]
    wing, tail = np.pi * p[ASPECT_RATIO], np.pi * p[TAIL_ASPECT_RATIO]
    induced = (clw * clw / (np.pi * p[ASPECT_RATIO]) + ratio * clt * clt / (np.pi * p[TAIL_ASPECT_RATIO])
               + ratio * clt * clw / (np.pi * p[ASPECT_RATIO]))
    # ∂/∂C_Lt of the induced drag, times ∂C_Lt/∂x; C_Lw depends on α only
    by_clt = (2.0 * ratio * clt / tail + ratio * clw / wing) * p[CL_T_ALPHA]
    by_clw = (2.0 * clw / wing + ratio * clt / wing) * p[CL_W_ALPHA]
    return C_D0 + induced, by_clw + by_clt * at_a, by_clt * at_d, by_clt * at_q, by_clt * at_v


def drag_coefficient(alpha, dphr, q, va, p):
    """C_D = C_D0 + C_Lw²/(π λ) + (S_t/S) C_Lt²/(π λ_t) + (S_t/S) C_Lt C_Lw/(π λ), eqs. (69)–(74)."""
    return drag_coefficient_jet(alpha, dphr, q, va, p)[0]


def pitch_moment_coefficient_jet(alpha, dphr, q, va, p, delta_el):
    """(C_m, ∂α, ∂δ, ∂q, ∂V): C_m = C_m0 + C_mα (α − α0) + C_mδ δ_PHR + C_mq q l_t / V_a + C_mel δ_el, eq. (75)."""
    k = p[CM_Q] * p[TAIL_ARM] / va
    return ((C_M0 + p[CM_ALPHA] * (alpha - ALPHA0) + p[CM_DPHR] * dphr + p[CM_Q] * q * p[TAIL_ARM] / va
             + C_MEL * delta_el), p[CM_ALPHA], p[CM_DPHR], k, -k * q / va)


def pitch_moment_coefficient(alpha, dphr, q, va, p, delta_el):
    """C_m = C_m0 + C_mα (α − α0) + C_mδ δ_PHR + C_mq q l_t / V_a + C_mel δ_el, eq. (75)."""
    return pitch_moment_coefficient_jet(alpha, dphr, q, va, p, delta_el)[0]


def trim_dphr_jet(alpha, q, va, p, delta_el):
    """(δ_PHRe, ∂α, ∂q, ∂V): C_m = 0 at (α, q, V_a); eq. (75) is linear in δ_PHR, so δ = −C_m(δ=0)/C_mδ."""
    cm, cm_a, _, cm_q, cm_v = pitch_moment_coefficient_jet(alpha, 0.0, q, va, p, delta_el)
    k = -1.0 / p[CM_DPHR]
    return -cm / p[CM_DPHR], k * cm_a, k * cm_q, k * cm_v


def trim_dphr(alpha, q, va, p, delta_el):
    """δ_PHRe making C_m = 0 at (α, q, V_a): eq. (75) is linear in δ_PHR, so δ = −C_m(δ=0)/C_mδ."""
    return trim_dphr_jet(alpha, q, va, p, delta_el)[0]


# --- State equations, eq. (3) ----------------------------------------------------------------

def derivative_jet(h, va, alpha, theta, q, dphr, dth, p, delta_el):
    """(ẋ, ∂(V̇_a, α̇, q̇)/∂(V_a, α, θ, q)): :func:`derivative` and the rows of A4 that are not θ̇ = q.

    Returns the six components of ẋ and three rows of four partials (V_a, α, θ, q), chain rule of
    the jets of this module (θ enters through γ = θ − α only).
    """
    return derivative_jet_at(density(h), speed_of_sound(h), va, alpha, theta, q, dphr, dth, p, delta_el)


def derivative_jet_at(rho, sound, va, alpha, theta, q, dphr, dth, p, delta_el):
    """:func:`derivative_jet` at the altitude of density ``rho`` and speed of sound ``sound`` (ISA, (21), (23))."""
    mach = va / sound
    qbar_s = 0.5 * rho * va * va * p[WING_AREA]
    qs_v = rho * va * p[WING_AREA]
    cl, cl_a, _, cl_q, cl_v = lift_coefficient_jet(alpha, dphr, q, va, p)
    cd, cd_a, _, cd_q, cd_v = drag_coefficient_jet(alpha, dphr, q, va, p)
    cm, cm_a, _, cm_q, cm_v = pitch_moment_coefficient_jet(alpha, dphr, q, va, p, delta_el)
    lift = qbar_s * cl
    drag = qbar_s * cd
    chord = p[MEAN_CHORD]
    moment = qbar_s * chord * cm
    force, _, force_m, _ = thrust_jet(rho, mach, dth, p[MAX_THRUST])
    force_v = force_m / sound
    gamma = theta - alpha
    m = p[MASS]
    cos_g, sin_g = np.cos(gamma), np.sin(gamma)
    cos_a, sin_a = np.cos(alpha), np.sin(alpha)
    f = (va * cos_g, va * sin_g,
         (force * cos_a - drag) / m - G0 * sin_g,
         q - (lift + force * sin_a) / (m * va) + G0 / va * cos_g,
         q,
         moment / p[INERTIA])
    lift_v, drag_v = qs_v * cl + qbar_s * cl_v, qs_v * cd + qbar_s * cd_v
    mva = m * va
    v_dot = ((force_v * cos_a - drag_v) / m, (-force * sin_a - qbar_s * cd_a) / m + G0 * cos_g, -G0 * cos_g,
             -qbar_s * cd_q / m)
    alpha_dot = (-(lift_v + force_v * sin_a) / mva + (lift + force * sin_a) / (mva * va) - G0 * cos_g / (va * va),
                 -(qbar_s * cl_a + force * cos_a) / mva + G0 * sin_g / va, -G0 * sin_g / va,
                 1.0 - qbar_s * cl_q / mva)
    k = chord / p[INERTIA]
    q_dot = (k * (qs_v * cm + qbar_s * cm_v), k * qbar_s * cm_a, 0.0 * k, k * qbar_s * cm_q)
    return f, (v_dot, alpha_dot, q_dot)


def derivative(h, va, alpha, theta, q, dphr, dth, p, delta_el):
    """ẋ = f(x, u) of eq. (3), component by component: (ẋ_G, ḣ_G, V̇_a, α̇, θ̇, q̇).

    ẋ_G = V_a cos γ, ḣ_G = V_a sin γ, V̇_a = (F cos α − D)/m − g sin γ,
    α̇ = q − (L + F sin α)/(m V_a) + g cos γ / V_a, θ̇ = q, q̇ = M / I_yy, γ = θ − α (2);
    L, D, M = ½ ρ V_a² S (C_L, C_D, c̄ C_m) (4), (5) and F of (24). x_G does not enter f.
    """
    return derivative_jet(h, va, alpha, theta, q, dphr, dth, p, delta_el)[0]


# --- Trim balances (SPEC decision 4) -----------------------------------------------------------

def trimmed_excess_jet(alpha, rho, va, gamma, load_factor, q, p):
    """(E, dE/dα, δ_PHRe, F, C_L, dC_L/dα) of :func:`trimmed_excess`, the slopes along the trimmed δ_PHRe(α)."""
    dphr, dphr_a, _, _ = trim_dphr_jet(alpha, q, va, p, 0.0)
    qbar_s = 0.5 * rho * va * va * p[WING_AREA]
    cl, cl_a, cl_d, _, _ = lift_coefficient_jet(alpha, dphr, q, va, p)
    cd, cd_a, cd_d, _, _ = drag_coefficient_jet(alpha, dphr, q, va, p)
    weight = p[MASS] * G0
    cos_a, sin_a = np.cos(alpha), np.sin(alpha)
    force = (qbar_s * cd + weight * np.sin(gamma)) / cos_a
    excess = qbar_s * cl + force * sin_a - load_factor * weight * np.cos(gamma)
    cl_t = cl_a + cl_d * dphr_a
    force_a = (qbar_s * (cd_a + cd_d * dphr_a) + force * sin_a) / cos_a
    return excess, qbar_s * cl_t + force_a * sin_a + force * cos_a, dphr, force, cl, cl_t


def trimmed_excess(alpha, rho, va, gamma, load_factor, q, p):
    """Lift excess E(α) = L + F sin α − n m g cos γ (N) with q̇ = 0 and V̇ = 0 solved in closed form.

    δ_PHR = δ_PHRe(α) (:func:`trim_dphr`) and F = (D + m g sin γ)/cos α; returns
    (E, δ_PHRe, F, C_L). With complex α, Im E / h is dE/dα (complex step); :func:`trimmed_excess_jet`
    gives it in real arithmetic.
    """
    excess, _, dphr, force, cl, _ = trimmed_excess_jet(alpha, rho, va, gamma, load_factor, q, p)
    return excess, dphr, force, cl


def trim_throttle(force, rho, mach, p):
    """δ_th giving the thrust ``force`` (N): F is linear in δ_th, eq. (24)."""
    return force / thrust(rho, mach, 1.0, p[MAX_THRUST])


def trim_balance(f, va, alpha, theta, q, load_factor):
    """The trim residual (V̇_a, lift balance, q̇) from ẋ = ``f`` of :func:`derivative`, SI (see :func:`trim_residual`)."""
    return f[2], f[3] - q + (load_factor - 1.0) * G0 * np.cos(theta - alpha) / va, f[5]


def trim_residual(h, va, alpha, theta, q, dphr, dth, load_factor, p):
    """Residual of the trim equations (V̇_a, lift balance, q̇), SI.

    For n = 1, q = 0 this is [V̇_a, α̇, q̇] of eq. (3); for a turn trim (n, q) the second
    component is α̇ − q + (n − 1) g cos γ / V_a, zero when L + F sin α = n m g cos γ.
    """
    return trim_balance(derivative(h, va, alpha, theta, q, dphr, dth, p, 0.0), va, alpha, theta, q, load_factor)
