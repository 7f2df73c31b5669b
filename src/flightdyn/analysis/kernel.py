"""The trim-grid kernel: trim, A4, eigenvalues and modes of every grid point, compiled by numba.

Nothing of the model is written here: every equation is a function of
:mod:`flightdyn.model.equations`, registered with numba by :mod:`flightdyn.model.compiled` and
compiled into this kernel. Per point, with no allocation (``parallel=True``, one point per ``prange`` step):

1. q̇ = 0 gives δ_PHRe linear in α, V̇ = 0 gives the thrust in closed form
   (:func:`~flightdyn.model.equations.trimmed_excess`);
2. the end of the front side: the peak of the trimmed C_L (closed form) or the first peak of the
   trimmed lift if it comes first (the coarse scan of :func:`flightdyn.analysis.trim.solve_trim`,
   stopped as soon as it cannot come first);
3. one safeguarded Newton iteration on α (slope in real arithmetic,
   :func:`~flightdyn.model.equations.trimmed_excess_jet`), bracketed below that end;
4. the residual of eq. (3) re-checked with the full model (< :data:`~flightdyn.analysis.trim.RESIDUAL_TOL`) and the status;
5. A4 from the real-arithmetic partials of :func:`~flightdyn.model.equations.derivative_jet`
   (forward-mode derivatives written with each model function; the same evaluation gives the
   residual of step 4), the characteristic polynomial in closed form (principal minors), its roots
   as two quadratic factors by Newton on the factorization (Bairstow; Ferrari in real arithmetic
   + one Newton polish per root where that does not converge), and the modes
   (:func:`flightdyn.analysis.modes.modes_from_eigenvalues`, scalar).

The per-point functions pass values (tuples), not arrays, and those that take arrays are compiled
without numba's reference-counted runtime (``_nrt=False``: they allocate nothing), so that a call
costs no atomic reference count; the outputs are written once, by index. Measured on a 10^5-point
A320 grid (perf), reference counting was a third of the time of a point, the quartic by Ferrari 0.13 µs,
``hypot`` in the sort of the modes 0.08 µs (squared moduli now).

Importing this module imports numba (about 0.3 s) and loads or compiles the kernel; it is imported
lazily by :mod:`flightdyn.analysis.grid` so that single-point commands never pay for it. The
compiled code is cached on disk (``cache=True``); the cache is keyed on the source of this module,
of :mod:`flightdyn.model.equations` and of :mod:`flightdyn.core.constants`
(:func:`flightdyn.model.compiled.cache_keyed_on_model`), so that a change of the model recompiles.
"""

from __future__ import annotations

import numba
import numpy as np

from flightdyn.analysis import trim as _trim
from flightdyn.analysis.modes import REAL_TOL
from flightdyn.core.constants import ALPHA0, G0
from flightdyn.core.status import STATUSES, Status
from flightdyn.model import compiled
from flightdyn.model import equations as eq

#: The sources the compiled code of this module is cached on (this file, the equations, the constants).
SOURCES = compiled.cache_keyed_on_model(__file__)

# --- constants of the solver (those of the array path, one home) --------------------------------

ALPHA_LOW = _trim.ALPHA_SEARCH_LOW
SCAN = np.arange(ALPHA0, _trim.ALPHA_SEARCH_HIGH + 0.5 * _trim.ALPHA_SCAN_STEP, _trim.ALPHA_SCAN_STEP)
SCAN_POINTS = len(SCAN)
SCAN_STEP = _trim.ALPHA_SCAN_STEP
SCAN_LAST = float(SCAN[-1])
SEARCH_HIGH = _trim.ALPHA_SEARCH_HIGH
XTOL = _trim.NEWTON_XTOL
RESIDUAL_TOL = _trim.RESIDUAL_TOL
CURVATURE_STEP = _trim.CURVATURE_STEP
ITERATIONS = 100
LN2 = float(np.log(2.0))
#: Points per work unit of the parallel loop (work arrays allocated once per unit).
BLOCK = 256

CODE = {s: i for i, s in enumerate(STATUSES)}
OK, THRUST_LIMITED, NO_EQUILIBRIUM, IDLE_LIMITED, NOT_CONVERGED = (
    CODE[Status.OK], CODE[Status.THRUST_LIMITED], CODE[Status.NO_EQUILIBRIUM], CODE[Status.IDLE_LIMITED],
    CODE[Status.NOT_CONVERGED])

#: Columns of the float output, per point.
FLOATS = ("alpha", "dphr", "dth", "cl", "residual", "alpha_max", "max_trimmed_lift_ratio",
          "sp_wn", "sp_zeta", "sp_period", "sp_t_half", "sp_t_double",
          "ph_wn", "ph_zeta", "ph_period", "ph_t_half", "ph_t_double")
#: Columns of the complex output: the four eigenvalues (phugoid pair, short-period pair), then the modes'.
COMPLEX = ("eig0", "eig1", "eig2", "eig3", "sp_eigenvalue", "ph_eigenvalue")
#: Columns of the boolean output.
BOOLS = ("sp_oscillatory", "ph_oscillatory")

_jit = numba.njit(cache=True, fastmath=False, error_model="numpy")
#: The per-point functions that take arrays, compiled without numba's reference-counted runtime
#: (they allocate nothing): an array argument then costs no atomic reference count per call,
#: about a fifth of the time of a point with it.
_jit_point = numba.njit(cache=True, fastmath=False, error_model="numpy", _nrt=False)


# --- trim --------------------------------------------------------------------------------------

@_jit_point
def _excess(alpha, rho, va, gamma, n, q, p):
    return eq.trimmed_excess(alpha, rho, va, gamma, n, q, p)[0]


@_jit_point
def _slope_curvature(alpha, rho, va, gamma, n, q, p):
    """(E', E'', 0, 0, 0, 0): the layout of :func:`~flightdyn.model.equations.trimmed_excess_jet` (E, E', …)."""
    slope = eq.trimmed_excess_jet(alpha, rho, va, gamma, n, q, p)[1]
    up = eq.trimmed_excess_jet(alpha + CURVATURE_STEP, rho, va, gamma, n, q, p)[1]
    down = eq.trimmed_excess_jet(alpha - CURVATURE_STEP, rho, va, gamma, n, q, p)[1]
    return slope, (up - down) / (2.0 * CURVATURE_STEP), 0.0, 0.0, 0.0, 0.0


@_jit_point
def _bracketed(lo, hi, x, f_lo, which, ftol, rho, va, gamma, n, q, p):
    """Root in [lo, hi] of E (which = 0) or of E' (which = 1) from ``x``, ``f_lo`` the value at ``lo``:
    Newton kept in the bracket, the rules of :func:`flightdyn.analysis.trim._bracketed_newton`, for one point.
    Returns (root, converged, the jet at the root (:func:`_slope_curvature` layout for which = 1), whether
    that jet was evaluated at the root).
    """
    for _ in range(ITERATIONS):
        if which == 0:
            z = eq.trimmed_excess_jet(x, rho, va, gamma, n, q, p)
        else:
            z = _slope_curvature(x, rho, va, gamma, n, q, p)
        f, df = z[0], z[1]
        step = f / df
        tol = XTOL * max(1.0, abs(x))
        if abs(step) <= tol or abs(hi - lo) <= tol or abs(f) <= ftol:
            return x, True, z, True
        if (f > 0) == (f_lo > 0) and (f < 0) == (f_lo < 0):
            lo = x
        else:
            hi = x
        newton = x - step
        if np.isfinite(newton) and min(lo, hi) <= newton <= max(lo, hi):
            x = newton
        else:
            x = 0.5 * (lo + hi)
    return x, abs(hi - lo) <= XTOL * max(1.0, abs(x)), z, False


@_jit
def _affine_terms(alpha, p):
    """(A, B, S, T) with E(α) = q̄S A + sin γ B − n m g cos γ and E'(α) = q̄S S + sin γ T at q = 0.

    At q = 0 the coefficients do not depend on V_a, so the lift excess of
    :func:`~flightdyn.model.equations.trimmed_excess` is affine in q̄S, sin γ and n cos γ; its
    terms are that function (and its slope, :func:`~flightdyn.model.equations.trimmed_excess_jet`) at
    q̄S = 1, γ = 0, n = 0 (A, S) and at q̄S = 0, γ = π/2, n = 0 (B, T).
    """
    unit_rho = 2.0 / p[eq.WING_AREA]
    za = eq.trimmed_excess_jet(alpha, unit_rho, 1.0, 0.0, 0.0, 0.0, p)
    zb = eq.trimmed_excess_jet(alpha, 0.0, 1.0, 0.5 * np.pi, 0.0, 0.0, p)
    return za[0], zb[0], za[1], zb[1]


#: Layout of the per-configuration table: c1, α_CL, the terms at ALPHA_LOW and at α_CL, then per scan angle.
T_C1, T_ALPHA_CL, T_LOW, T_CL, T_SCAN = 0, 1, 2, 6, 10
TABLE = T_SCAN + 4 * SCAN_POINTS


@_jit
def configuration_table(p, out):
    """Everything of the trim that depends on the configuration only (q = 0), into ``out`` (TABLE,).

    c1 (the slope of the trimmed C_L without the stall term, at α0), α_CL of
    :func:`~flightdyn.model.equations.lift_peak_alpha`, and the affine terms (:func:`_affine_terms`)
    at ALPHA_LOW, at α_CL and at every angle of the coarse scan of the array path.
    """
    c1 = eq.trimmed_excess_jet(ALPHA0, 1.0, 1.0, 0.0, 1.0, 0.0, p)[5]
    alpha_cl = eq.lift_peak_alpha(c1)
    out[T_C1], out[T_ALPHA_CL] = c1, alpha_cl
    out[T_LOW], out[T_LOW + 1], out[T_LOW + 2], out[T_LOW + 3] = _affine_terms(ALPHA_LOW, p)
    out[T_CL], out[T_CL + 1], out[T_CL + 2], out[T_CL + 3] = _affine_terms(alpha_cl, p)
    for k in range(SCAN_POINTS):
        j = T_SCAN + 4 * k
        out[j], out[j + 1], out[j + 2], out[j + 3] = _affine_terms(SCAN[k], p)


@_jit_point
def _front_side_end(t, qs, sin_g, rho, va, gamma, n, p):
    """(end of the front side k or −1, converged, α): min(peak of C_Le, first peak of the trimmed lift).

    The coarse scan of the array path on the tabulated slopes, stopped where a peak of the trimmed
    lift can no longer come before the peak of C_Le; where the first falling bracket holds the peak
    of C_Le, the slope there decides (one sign change in a 2° bracket). Returns the index of the
    last scan angle below the end (−1: none), the convergence and the end.
    """
    alpha_cl = t[T_ALPHA_CL]
    last = -1
    for k in range(SCAN_POINTS):
        if k > 0 and SCAN[k - 1] >= alpha_cl:
            break  # a peak of the trimmed lift from here on comes after the peak of C_Le
        j = T_SCAN + 4 * k
        if qs * t[j + 2] + sin_g * t[j + 3] < 0:
            if k == 0:
                return -1, True, min(ALPHA0, alpha_cl)
            lo, hi = SCAN[k - 1], SCAN[k]
            if alpha_cl < hi:
                if qs * t[T_CL + 2] + sin_g * t[T_CL + 3] >= 0:
                    return k - 1, True, alpha_cl
                hi = alpha_cl
            floor = 1e-13 * qs * abs(t[T_C1])
            f_lo = qs * t[j - 2] + sin_g * t[j - 1]
            peak, ok, _, _ = _bracketed(lo, hi, 0.5 * (lo + hi), f_lo, 1, floor, rho, va, gamma, n, 0.0, p)
            return k - 1, ok, min(peak, alpha_cl)
        last = k
    return last, True, min(SEARCH_HIGH, alpha_cl)


#: The rows of A4 of a point with no trim.
NAN_ROWS = ((np.nan,) * 4,) * 3


@_jit_point
def trim_point(p, t, rho, sound, va, gamma, n):
    """Trim one point (q = 0): (status code, α_max, H_max/required, α, δ_PHR, δ_th, C_L, residual, rows).

    ``t``: :func:`configuration_table` of the configuration ``p``; ``rho``, ``sound``: density and speed
    of sound at the altitude (:func:`altitude_table`). ``rows``: the rows (V̇_a, α̇, q̇) of A4 at the
    trim (:func:`a4_from_jet`; θ̇ = q is the fourth): the one evaluation of
    :func:`~flightdyn.model.equations.derivative_jet_at` gives the residual and A4. α … rows are NaN
    where the trim did not converge. Values, not arrays: no work array and no reference counting per point.
    """
    q = 0.0
    mach = va / sound
    qs = 0.5 * rho * va * va * p[eq.WING_AREA]
    sin_g = np.sin(gamma)
    required = n * p[eq.MASS] * G0 * np.cos(gamma)
    last, peak_ok, limit = _front_side_end(t, qs, sin_g, rho, va, gamma, n, p)
    if limit == t[T_ALPHA_CL]:
        e_limit = qs * t[T_CL] + sin_g * t[T_CL + 1] - required
    else:
        e_limit = _excess(limit, rho, va, gamma, n, q, p)
    ratio = (e_limit + required) / required
    nan = np.nan
    e_low = qs * t[T_LOW] + sin_g * t[T_LOW + 1] - required
    if not (e_limit >= 0 and e_low < 0):
        return NO_EQUILIBRIUM, limit, ratio, nan, nan, nan, nan, nan, NAN_ROWS
    # Regula falsi on the tabulated values (ALPHA_LOW, the scan angles below the end, the end): the start.
    lo, fa, hi, fb = ALPHA_LOW, e_low, limit, e_limit
    for k in range(last + 1):
        if SCAN[k] <= ALPHA_LOW:
            continue
        j = T_SCAN + 4 * k
        fk = qs * t[j] + sin_g * t[j + 1] - required
        if fk < 0:
            lo, fa = SCAN[k], fk
        else:
            hi, fb = SCAN[k], fk
            break
    guess = lo - fa * (hi - lo) / (fb - fa) if fb != fa else 0.5 * (lo + hi)
    if not ALPHA_LOW < guess < limit:
        guess = 0.5 * (ALPHA_LOW + limit)
    alpha, ok, z, fresh = _bracketed(lo, hi, guess, fa, 0, 1e-13 * abs(required), rho, va, gamma, n, q, p)
    if not fresh:
        z = eq.trimmed_excess_jet(alpha, rho, va, gamma, n, q, p)
    dphr, force, cl = z[2], z[3], z[4]
    dth = eq.trim_throttle(force, rho, mach, p)
    f, rows = eq.derivative_jet_at(rho, sound, va, alpha, alpha + gamma, q, dphr, dth, p, 0.0)
    r = eq.trim_balance(f, va, alpha, alpha + gamma, q, n)
    residual = max(abs(r[0]), abs(r[1]), abs(r[2]))
    if not (ok and peak_ok and residual < RESIDUAL_TOL):
        return NOT_CONVERGED, limit, ratio, nan, nan, nan, nan, nan, NAN_ROWS
    code = THRUST_LIMITED if dth > 1.0 else (IDLE_LIMITED if dth < 0.0 else OK)
    return code, limit, ratio, alpha, dphr, dth, cl, residual, rows


# --- A4, eigenvalues, modes -----------------------------------------------------------------------

@_jit
def a4_point(p, h, va, alpha, theta, q, dphr, dth, a):
    """A4 = ∂[V̇_a, α̇, θ̇, q̇]/∂[V_a, α, θ, q] into ``a`` (4, 4): the real-arithmetic partials of
    :func:`~flightdyn.model.equations.derivative_jet` (θ̇ = q exactly)."""
    a4_from_jet(eq.derivative_jet(h, va, alpha, theta, q, dphr, dth, p, 0.0)[1], a)


@_jit
def a4_from_jet(rows, a):
    """A4 into ``a`` (4, 4) from the rows (V̇_a, α̇, q̇) of :func:`~flightdyn.model.equations.derivative_jet`."""
    v_dot, alpha_dot, q_dot = rows
    a[0, 0], a[0, 1], a[0, 2], a[0, 3] = v_dot
    a[1, 0], a[1, 1], a[1, 2], a[1, 3] = alpha_dot
    a[2, 0], a[2, 1], a[2, 2], a[2, 3] = 0.0, 0.0, 0.0, 1.0
    a[3, 0], a[3, 1], a[3, 2], a[3, 3] = q_dot


@_jit
def _largest_resolvent_root(p, r, q):
    """Largest real root m of m³ + p m² + (p²/4 − r) m − q²/8 (Cardano or trigonometric), Newton-polished."""
    b1 = p * p / 4.0 - r
    c0 = -q * q / 8.0
    big_p = b1 - p * p / 3.0
    big_q = 2.0 * p**3 / 27.0 - p * b1 / 3.0 + c0
    disc = big_q * big_q / 4.0 + big_p**3 / 27.0
    if disc > 0:
        root = np.sqrt(disc)
        t = np.cbrt(-big_q / 2.0 + root) + np.cbrt(-big_q / 2.0 - root)
    elif big_p < 0:
        arg = 1.5 * big_q / big_p * np.sqrt(-3.0 / big_p)
        t = 2.0 * np.sqrt(-big_p / 3.0) * np.cos(np.arccos(min(1.0, max(-1.0, arg))) / 3.0)
    else:
        t = 0.0
    m = t - p / 3.0
    for _ in range(2):
        g = ((m + p) * m + b1) * m + c0
        dg = (3.0 * m + 2.0 * p) * m + b1
        if dg != 0:
            m -= g / dg
    return m


@_jit
def _quadratic(b, c, shift):
    """The roots of y² + b y + c (real b, c) minus ``shift``, as two complex numbers."""
    disc = b * b - 4.0 * c
    if disc >= 0:
        root = np.sqrt(disc)
        big = -0.5 * (b + root if b >= 0 else b - root)  # no cancellation
        y2 = c / big if big != 0 else -b - big
        return complex(big - shift), complex(y2 - shift)
    im = 0.5 * np.sqrt(-disc)
    return complex(-0.5 * b - shift, im), complex(-0.5 * b - shift, -im)


#: Newton iterations of :func:`_two_quadratics` before it gives up (it takes 3 to 5 on the grids).
FACTOR_ITERATIONS = 12
EPS = float(np.finfo(float).eps)
NAN_ROOTS = (complex(np.nan),) * 4


@_jit
def _two_quadratics(c3, c2, c1, c0):
    """Roots of λ⁴ + c3 λ³ + c2 λ² + c1 λ + c0 as two quadratic factors (λ² + b λ + c)(λ² + d λ + e).

    Newton on (b, c) (Bairstow's method) with d = c3 − b and e = c2 − c − b d, so that the λ³ and λ²
    coefficients hold exactly, driving r1 = b e + c d − c1 and r0 = c e − c0 to round-off. The
    start is the classical factorization of the longitudinal quartic (a small phugoid pair next
    to a large short-period pair): c = c0/c2, b = (c1 − c3 c)/c2. Returns (converged, the four
    roots); where the iteration does not reach round-off, :func:`quartic` uses Ferrari.
    """
    if c2 == 0.0:
        return (False,) + NAN_ROOTS
    c = c0 / c2
    b = (c1 - c3 * c) / c2
    for _ in range(FACTOR_ITERATIONS):
        d = c3 - b
        e = c2 - c - b * d
        r1 = b * e + c * d - c1
        r0 = c * e - c0
        if (abs(r1) <= 4.0 * EPS * (abs(b * e) + abs(c * d) + abs(c1))
                and abs(r0) <= 4.0 * EPS * (abs(c * e) + abs(c0))):
            if not (np.isfinite(b) and np.isfinite(c) and np.isfinite(d) and np.isfinite(e)):
                return (False,) + NAN_ROOTS
            return (True,) + _quadratic(b, c, 0.0) + _quadratic(d, e, 0.0)
        j11, j12 = e + b * (b - d) - c, d - b  # ∂(r1, r0)/∂(b, c)
        j21, j22 = c * (b - d), e - c
        det = j11 * j22 - j12 * j21
        if det == 0.0 or not np.isfinite(det):
            return (False,) + NAN_ROOTS
        b -= (r1 * j22 - j12 * r0) / det
        c -= (j11 * r0 - j21 * r1) / det
    return (False,) + NAN_ROOTS


@_jit
def _polish(x, c3, c2, c1, c0):
    """One Newton step on λ⁴ + c3 λ³ + c2 λ² + c1 λ + c0 from ``x`` (the complex division written out)."""
    value = (((x + c3) * x + c2) * x + c1) * x + c0
    slope = ((4.0 * x + 3.0 * c3) * x + 2.0 * c2) * x + c1
    norm = slope.real * slope.real + slope.imag * slope.imag
    if norm > 0:
        return complex(x.real - (value.real * slope.real + value.imag * slope.imag) / norm,
                       x.imag - (value.imag * slope.real - value.real * slope.imag) / norm)
    return x


@_jit
def quartic(c3, c2, c1, c0):
    """The four roots of λ⁴ + c3 λ³ + c2 λ² + c1 λ + c0 (real coefficients), as complex numbers.

    Two quadratic factors by :func:`_two_quadratics` where it converges (the grids' points), else
    Ferrari in real arithmetic: the depressed quartic y⁴ + p y² + q y + r, the largest real root m
    of its resolvent cubic, two real quadratics y² ∓ √(2m) y + p/2 + m ± q/(2√(2m)); then one
    Newton polish per root on the original polynomial (the method of
    :func:`flightdyn.analysis.modes.quartic_roots`).
    """
    ok, l0, l1, l2, l3 = _two_quadratics(c3, c2, c1, c0)
    if ok:
        return l0, l1, l2, l3
    p = c2 - 3.0 * c3 * c3 / 8.0
    q = c1 - c3 * c2 / 2.0 + c3**3 / 8.0
    r = c0 - c3 * c1 / 4.0 + c3 * c3 * c2 / 16.0 - 3.0 * c3**4 / 256.0
    m = _largest_resolvent_root(p, r, q)
    shift = c3 / 4.0
    if m > 0:
        s = np.sqrt(2.0 * m)
        t = q / (2.0 * s)
        l0, l1 = _quadratic(-s, p / 2.0 + m + t, shift)
        l2, l3 = _quadratic(s, p / 2.0 + m - t, shift)
    else:  # q = 0: biquadratic, y² = z with z² + p z + r = 0
        disc = np.sqrt(complex(p * p - 4.0 * r))
        y0, y2 = np.sqrt((-p + disc) / 2.0), np.sqrt((-p - disc) / 2.0)
        l0, l1, l2, l3 = y0 - shift, -y0 - shift, y2 - shift, -y2 - shift
    return (_polish(l0, c3, c2, c1, c0), _polish(l1, c3, c2, c1, c0), _polish(l2, c3, c2, c1, c0),
            _polish(l3, c3, c2, c1, c0))


@_jit
def charpoly(a):
    """(c3, c2, c1, c0) of det(λI − A) = λ⁴ + c3 λ³ + c2 λ² + c1 λ + c0 of a 4 x 4 array ``a`` (:func:`charpoly_rows`)."""
    return charpoly_rows((a[0, 0], a[0, 1], a[0, 2], a[0, 3]), (a[1, 0], a[1, 1], a[1, 2], a[1, 3]),
                         (a[2, 0], a[2, 1], a[2, 2], a[2, 3]), (a[3, 0], a[3, 1], a[3, 2], a[3, 3]))


@_jit
def charpoly_rows(r0, r1, r2, r3):
    """(c3, c2, c1, c0) of det(λI − A) = λ⁴ + c3 λ³ + c2 λ² + c1 λ + c0 of the 4 x 4 matrix of rows ``r0`` … ``r3``, in closed form.
    c3 = −tr A, c2 = Σ of the 2 x 2 principal minors, c1 = −Σ of the 3 x 3 ones, c0 = det A
    (Laplace expansion on 2 x 2 minors of the first two rows and of the last two).
    """
    a00, a01, a02, a03 = r0
    a10, a11, a12, a13 = r1
    a20, a21, a22, a23 = r2
    a30, a31, a32, a33 = r3
    # 2 x 2 minors of rows (0, 1) and of rows (2, 3), columns (i, j)
    s01, s02, s03 = a00 * a11 - a01 * a10, a00 * a12 - a02 * a10, a00 * a13 - a03 * a10
    s12, s13, s23 = a01 * a12 - a02 * a11, a01 * a13 - a03 * a11, a02 * a13 - a03 * a12
    c01, c02, c03 = a20 * a31 - a21 * a30, a20 * a32 - a22 * a30, a20 * a33 - a23 * a30
    c12, c13, c23 = a21 * a32 - a22 * a31, a21 * a33 - a23 * a31, a22 * a33 - a23 * a32
    det = s01 * c23 - s02 * c13 + s03 * c12 + s12 * c03 - s13 * c02 + s23 * c01
    minors2 = (s01 + c23 + (a00 * a22 - a02 * a20) + (a00 * a33 - a03 * a30) + (a11 * a22 - a12 * a21)
               + (a11 * a33 - a13 * a31))
    # 3 x 3 principal minors: drop index 3, 2, 1, 0
    m3 = a00 * (a11 * a22 - a12 * a21) - a01 * (a10 * a22 - a12 * a20) + a02 * (a10 * a21 - a11 * a20)
    m2 = a00 * (a11 * a33 - a13 * a31) - a01 * (a10 * a33 - a13 * a30) + a03 * (a10 * a31 - a11 * a30)
    m1 = a00 * c23 - a02 * (a20 * a33 - a23 * a30) + a03 * (a20 * a32 - a22 * a30)
    m0 = a11 * c23 - a12 * (a21 * a33 - a23 * a31) + a13 * (a21 * a32 - a22 * a31)
    return -(a00 + a11 + a22 + a33), minors2, -(m3 + m2 + m1 + m0), det


#: REAL_TOL squared: |Im λ| > REAL_TOL |λ| is tested as Im² > REAL_TOL² |λ|² (no hypot).
REAL_TOL2 = REAL_TOL * REAL_TOL


@_jit
def _modulus2(z):
    """|z|², +inf where z is not finite (the key of the array path's sort)."""
    m2 = z.real * z.real + z.imag * z.imag
    return m2 if np.isfinite(z.real) and np.isfinite(z.imag) else np.inf


@_jit
def _is_real(z):
    """|Im z| <= REAL_TOL |z| (:data:`flightdyn.analysis.modes.REAL_TOL`), squared."""
    return z.imag * z.imag <= REAL_TOL2 * _modulus2(z)


@_jit
def _describe(l1, l2):
    """(ω_n, ζ, period, t_half, t_double, eigenvalue, oscillatory) of a pair (as :func:`~flightdyn.analysis.modes.describe_pair`)."""
    scale2 = max(_modulus2(l1), _modulus2(l2))
    finite = np.isfinite(scale2)
    oscillatory = l1.imag * l1.imag > REAL_TOL2 * scale2 and finite
    upper = l1 if l1.imag >= 0 else l2
    dominant = l1.real if l1.real >= l2.real else l2.real
    product = (l1 * l2).real
    wn = np.sqrt(abs(product)) if product > 0 else np.nan
    zeta = -(l1 + l2).real / (2.0 * wn)
    sigma = upper.real if oscillatory else dominant
    period = 2.0 * np.pi / abs(upper.imag) if oscillatory else np.nan
    t_half = LN2 / -sigma if sigma < 0 else np.nan
    t_double = LN2 / sigma if sigma > 0 else np.nan
    eig = (upper if oscillatory else complex(dominant)) if finite else complex(np.nan)
    return wn, zeta, period, t_half, t_double, eig, oscillatory


@_jit
def _ordered_pair(x, y):
    """A complex pair ordered by Im; a real pair as it is (:func:`flightdyn.analysis.modes._by_imaginary_part`)."""
    if x.imag > y.imag and not _is_real(x):
        return y, x
    return x, y


@_jit
def _conjugates(x, y):
    """Whether (x, y) is an exactly conjugate oscillatory pair (the output of :func:`_quadratic` for a negative discriminant)."""
    return x.real == y.real and x.imag == -y.imag and not _is_real(x)


@_jit
def _key_less(kb, ka):
    """Key ``kb`` before key ``ka`` (lexicographic, as tuples compare, NaN never before)."""
    for k in range(3):
        if kb[k] != ka[k]:
            return kb[k] < ka[k]
    return False


@_jit
def _sorted4(l0, l1, l2, l3):
    """The four eigenvalues in the order of the array path's stable lexsort on (real?, |λ|, Im).

    Each one's place is its stable rank: the number of others before it by key, plus the equal
    ones that come first. NaN where the ranks are not a permutation (keys not comparable).
    """
    ls = (l0, l1, l2, l3)
    ks = ((1.0 if _is_real(l0) else 0.0, _modulus2(l0), l0.imag), (1.0 if _is_real(l1) else 0.0, _modulus2(l1), l1.imag),
          (1.0 if _is_real(l2) else 0.0, _modulus2(l2), l2.imag), (1.0 if _is_real(l3) else 0.0, _modulus2(l3), l3.imag))
    out0 = out1 = out2 = out3 = complex(np.nan)
    seen = 0
    for i in range(4):
        rank = 0
        for j in range(4):
            if j != i and (_key_less(ks[j], ks[i]) or (j < i and not _key_less(ks[i], ks[j]))):
                rank += 1
        seen |= 1 << rank
        if rank == 0:
            out0 = ls[i]
        elif rank == 1:
            out1 = ls[i]
        elif rank == 2:
            out2 = ls[i]
        else:
            out3 = ls[i]
    if seen != 15:
        return NAN_ROOTS
    return out0, out1, out2, out3


@_jit
def modes_point(l0, l1, l2, l3):
    """Split four eigenvalues into phugoid and short period (:func:`~flightdyn.analysis.modes.modes_from_eigenvalues`).

    The eigenvalues sorted by (real?, |λ|, Im), the first two a pair, the last two the other, the
    pair of larger |λ1 λ2| the short period (moduli compared squared). Two conjugate pairs (λ0, λ1),
    (λ2, λ3) of distinct moduli are put in that order directly, otherwise :func:`_sorted4`.
    Returns (the :func:`_describe` of the short period, that of the phugoid, (ph0, ph1, sp0, sp1)).
    """
    m0, m2 = _modulus2(l0), _modulus2(l2)
    if (_conjugates(l0, l1) and _conjugates(l2, l3) and np.isfinite(m0) and np.isfinite(m2)
            and abs(m0 - m2) > 1e-12 * max(m0, m2)):
        if m2 < m0:
            l0, l1, l2, l3 = l2, l3, l0, l1
        f0, f1 = (l1, l0) if l0.imag > 0 else (l0, l1)
        s0, s1 = (l3, l2) if l2.imag > 0 else (l2, l3)
    else:
        f0, f1, s0, s1 = _sorted4(l0, l1, l2, l3)
    if _modulus2(f0 * f1) > _modulus2(s0 * s1):
        sp0, sp1, ph0, ph1 = f0, f1, s0, s1
    else:
        sp0, sp1, ph0, ph1 = s0, s1, f0, f1
    sp0, sp1 = _ordered_pair(sp0, sp1)
    ph0, ph1 = _ordered_pair(ph0, ph1)
    return _describe(sp0, sp1), _describe(ph0, ph1), (ph0, ph1, sp0, sp1)


@_jit_point
def _grid_point(i, ia, ih, im, js, ik, ptab, tables, altitudes, machs, gamma, fo, co, bo, status):
    """Everything of grid point ``i``, at index (aircraft, altitude, Mach, m_s, k_m) = (ia, ih, im, js, ik); returns V_a.

    ``altitudes``: (nh, 2) density and speed of sound of each altitude (:func:`altitude_table`).
    The per-point work passes values, not arrays; the outputs are written here, by index.
    """
    rho, sound = altitudes[ih, 0], altitudes[ih, 1]
    va = machs[im] * sound
    code, alpha_max, ratio, alpha, dphr, dth, cl, residual, rows = trim_point(
        ptab[ia, js, ik], tables[ia, js, ik], rho, sound, va, gamma, 1.0)
    status[i] = code
    fo[0, i], fo[1, i], fo[2, i], fo[3, i], fo[4, i], fo[5, i], fo[6, i] = (alpha, dphr, dth, cl, residual, alpha_max,
                                                                         ratio)
    if code == OK or code == THRUST_LIMITED or code == IDLE_LIMITED:
        v_dot, alpha_dot, q_dot = rows
        c3, c2, c1, c0 = charpoly_rows(v_dot, alpha_dot, (0.0, 0.0, 0.0, 1.0), q_dot)
        l0, l1, l2, l3 = quartic(c3, c2, c1, c0)
        sp, ph, pairs = modes_point(l0, l1, l2, l3)
        fo[7, i], fo[8, i], fo[9, i], fo[10, i], fo[11, i] = sp[0], sp[1], sp[2], sp[3], sp[4]
        fo[12, i], fo[13, i], fo[14, i], fo[15, i], fo[16, i] = ph[0], ph[1], ph[2], ph[3], ph[4]
        for j in range(4):
            co[j, i] = pairs[j]
        co[4, i], co[5, i] = sp[5], ph[5]
        bo[0, i], bo[1, i] = sp[6], ph[6]
    else:
        for j in range(7, 17):
            fo[j, i] = np.nan
        for j in range(6):
            co[j, i] = complex(np.nan)
        bo[0, i] = False
        bo[1, i] = False
    return va


@_jit
def _grid_index(i, nh, nm, ns, nk):
    """(aircraft, altitude, Mach, m_s, k_m) index of point ``i`` of a C-order grid of those sizes."""
    r, ik = divmod(i, nk)
    r, js = divmod(r, ns)
    r, im = divmod(r, nm)
    ia, ih = divmod(r, nh)
    return ia, ih, im, js, ik


@_jit_point
def _grid_block(b, start, stop, ptab, tables, altitudes, machs, gamma, fo, co, bo, status, va):
    """Points of block ``b``. The index of a point is divided out (:func:`_grid_index`) only where the
    innermost one (k_m) starts again, and counted up in between: an integer division costs more
    than a trim's arithmetic."""
    nh, nm, ns, nk = altitudes.shape[0], machs.shape[0], ptab.shape[1], ptab.shape[2]
    first = start + b * BLOCK
    ia, ih, im, js, ik = _grid_index(first, nh, nm, ns, nk)
    for i in range(first, min(stop, first + BLOCK)):
        if ik == nk:
            ia, ih, im, js, ik = _grid_index(i, nh, nm, ns, nk)
        va[i] = _grid_point(i, ia, ih, im, js, ik, ptab, tables, altitudes, machs, gamma, fo, co, bo, status)
        ik += 1


@_jit
def altitude_table(altitudes):
    """(ρ, a) of every altitude (eqs. (21), (23)) → (nh, 2): computed once per altitude of a grid."""
    out = np.empty((altitudes.shape[0], 2))
    for i in range(altitudes.shape[0]):
        out[i, 0] = eq.density(altitudes[i])
        out[i, 1] = eq.speed_of_sound(altitudes[i])
    return out


@_jit
def configuration_tables(ptab):
    """:func:`configuration_table` of every configuration of ``ptab`` (na, ns, nk, P) → (na, ns, nk, TABLE)."""
    out = np.empty(ptab.shape[:3] + (TABLE,))
    for i in range(ptab.shape[0]):
        for j in range(ptab.shape[1]):
            for k in range(ptab.shape[2]):
                configuration_table(ptab[i, j, k], out[i, j, k])
    return out


@numba.njit(cache=True, parallel=True, error_model="numpy", _nrt=False)
def grid_kernel(start, stop, ptab, tables, altitudes, machs, gamma, fo, co, bo, status, va):
    """Points ``start`` to ``stop`` of a grid, blocks of :data:`BLOCK` points in parallel; writes every output."""
    for b in numba.prange((stop - start + BLOCK - 1) // BLOCK):
        _grid_block(b, start, stop, ptab, tables, altitudes, machs, gamma, fo, co, bo, status, va)


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def grid_kernel_serial(start, stop, ptab, tables, altitudes, machs, gamma, fo, co, bo, status, va):
    """:func:`grid_kernel` on one thread (the reference of the benchmarks)."""
    for b in range((stop - start + BLOCK - 1) // BLOCK):
        _grid_block(b, start, stop, ptab, tables, altitudes, machs, gamma, fo, co, bo, status, va)


def parameter_table(cfg, shape) -> np.ndarray:
    """The coefficients ``p`` of every configuration, float64 of shape ``(*shape, len(PARAMS))``, C-contiguous."""
    out = np.empty(tuple(shape) + (len(eq.PARAMS),))
    for j, v in enumerate(eq.params(cfg)):
        out[..., j] = v
    return out


#: Seconds of the first compile, announced when the cache is cold: the one-thread kernel with the
#: functions it shares (7.8 s on a fresh clone, quiet 2-core machine, BENCHMARKS.md), and (True key)
#: the parallel kernel once those are cached (1.5 s); rounded up.
COMPILE_SECONDS = {False: 10.0, True: 2.0}
#: Below this many points the grid runs on one thread: starting the threads costs more than it saves.
PARALLEL_MIN_POINTS = 20_000


def run_grid(ptab, altitudes, machs, gamma: float, *, parallel: bool | None = None, chunk_points: int | None = None,
             progress=None):
    """Run the kernel on the grid (aircraft x altitude x Mach x m_s x k_m) of ``ptab`` (na, ns, nk, P).

    ``parallel``: both cores (``numba.prange``) or one; default: both from :data:`PARALLEL_MIN_POINTS` on.
    ``chunk_points``: the kernel is called on blocks of that many points (``progress(done, total)``
    after each); the kernel writes into the outputs directly, so the blocks change nothing else.
    Returns (status codes int8 (N,), floats (len(FLOATS), N), complex (len(COMPLEX), N), bools (2, N), V_a (N,)).
    """
    n = ptab.shape[0] * len(altitudes) * len(machs) * ptab.shape[1] * ptab.shape[2]
    fo = np.empty((len(FLOATS), n))
    co = np.empty((len(COMPLEX), n), dtype=np.complex128)
    bo = np.empty((len(BOOLS), n), dtype=np.bool_)
    status = np.empty(n, dtype=np.int8)
    va = np.empty(n)
    if parallel is None:
        parallel = n >= PARALLEL_MIN_POINTS
    kernel = grid_kernel if parallel else grid_kernel_serial
    compiled.announce_compile(kernel, "the parallel grid kernel" if parallel else "the grid kernel",
                              COMPILE_SECONDS[parallel and not compiled.cache_is_cold(grid_kernel_serial)])
    ptab = np.ascontiguousarray(ptab, dtype=float)
    tables = configuration_tables(ptab)
    altitudes = altitude_table(np.ascontiguousarray(altitudes, dtype=float))
    machs = np.ascontiguousarray(machs, dtype=float)
    step = n if chunk_points is None else max(1, int(chunk_points))
    for start in range(0, n, step):
        stop = min(n, start + step)
        kernel(start, stop, ptab, tables, altitudes, machs, float(gamma), fo, co, bo, status, va)
        if progress:
            progress(stop, n)
    return status, fo, co, bo, va
