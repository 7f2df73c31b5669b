"""The typed results of the studies: one frozen class of numbers per question.

Each study function (:mod:`flightdyn.studies.session1` …) returns a :class:`~flightdyn.studies.base.Study`
whose ``numbers`` is one of these: its fields are the values the finding quotes and the slides
read, in SI (angles in rad unless the name says ``_deg``; keys of the nested tables name their
parameter, ``"3000m"``, ``"M0.40"``, ``"ms 0.2"``). They are read as attributes
(``study.numbers.altitude_ratio``) or by name (``study.numbers["altitude_ratio"]``: the mapping view of
:class:`~flightdyn.studies.base.Numbers`, whose names are those of ``summary.json``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd

from flightdyn.qualities.handling import HandlingLevels
from flightdyn.studies.base import Numbers


# --- Session 1 (seed §4): the aircraft model, q = 0 -----------------------------------------------


@dataclass(frozen=True, eq=False)
class MaxThrustNumbers(Numbers):
    """S1Q1, eq. (24): the maximum thrust (N) at each altitude and at the ends of the Mach range, keyed
    ``"3000m"`` then ``"M0.40"``; its ratio between the altitudes, the density law's ratio (ρ₂/ρ₁)^k, its
    ratio across the Mach range, and F0 (N)."""

    max_thrust_n: Mapping[str, Mapping[str, float]]
    altitude_ratio: float
    density_ratio_power: float
    mach_ratio: float
    f0_n: float


@dataclass(frozen=True, eq=False)
class LiftNumbers(Numbers):
    """S1Q2, eq. (59): the stall incidence, C_L max for each δ_PHR (keyed ``"-30deg"``), C_Lα and C_Lδ
    (per rad), and the incidence up to which the lift stays within ``linear_tolerance`` of its linear law."""

    stall_alpha_rad: float
    stall_alpha_deg: float
    cl_max: Mapping[str, float]
    cl_alpha_per_rad: float
    cl_dphr_per_rad: float
    linear_lift_alpha_deg: float
    linear_tolerance: float


@dataclass(frozen=True, eq=False)
class PitchMomentNumbers(Numbers):
    """S1Q3, eqs. (75), (77): C_mα (per rad) for each static margin (keyed ``"-0.1"`` …) and C_m0."""

    cm_alpha_per_rad: Mapping[str, float]
    cm0: float


@dataclass(frozen=True, eq=False)
class TrimDeflectionNumbers(Numbers):
    """S1Q4: the tail volume, dδ_PHRe/dα for each tail volume and static margin (keyed
    ``"Vt x0.5"`` then ``"ms -0.1"``), and δ_PHRe at α = α0 (deg) for each tail volume."""

    tail_volume: float
    slope: Mapping[str, Mapping[str, float]]
    dphr_at_alpha0_deg: Mapping[str, float]


@dataclass(frozen=True, eq=False)
class TrimmedLiftNumbers(Numbers):
    """S1Q5: for each static margin, the trimmed lift slope (per rad), C_Le max and its
    incidence (deg)."""

    slope_per_rad: Mapping[str, float]
    cle_max: Mapping[str, float]
    alpha_cle_max_deg: Mapping[str, float]


@dataclass(frozen=True, eq=False)
class TrimmedPolarNumbers(Numbers):
    """S1Q6: the maximum lift-to-drag ratio for each static margin (value, margin, α in
    rad), C_Le there, and the spread of C_De between the margins at equal lift."""

    max_lift_to_drag: Sequence[Mapping[str, float]]
    cl_at_max_ld: Mapping[str, float]
    drag_spread_at_equal_lift: float


@dataclass(frozen=True, eq=False)
class PitchRateNumbers(Numbers):
    """S1Q7: why q = 0 in session 1: the pitch rate's peak (rad/s) and its time (s) after a release at the
    ``point``, the trim C_L, the q-terms' share of C_L and C_m, and what is left of q after 30 s."""

    point: Mapping[str, float]
    q_peak_radps: float
    t_peak_s: float
    cl_trim: float
    dcl_q: float
    dcm_q: float
    dcm_alpha: float
    q_after_30s_radps: float


# --- Session 2: trim and linearisation ------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class ThrustNeededNumbers(Numbers):
    """S2Q1: one row per (m_s, k_m) and altitude: the least thrust needed in level flight (kN) and its Mach,
    W/(L/D)max, and the Mach range that trims."""

    rows: Sequence[Mapping[str, Any]]


@dataclass(frozen=True, eq=False)
class TrimVsAltitudeNumbers(Numbers):
    """S2Q2: the trim values' rows against altitude, and the sign of each one's trend with altitude
    (keyed ``"M0.4 alpha"``)."""

    rows: Sequence[Mapping[str, Any]]
    trend_sign: Mapping[str, float]


@dataclass(frozen=True, eq=False)
class SmallAlphaNumbers(Numbers):
    """S2Q3: the small-incidence method against the exact trim: its ``point``, the ``chosen`` trim, the
    largest errors over the grid, the points solved and left unsolved, and the trimmed lift curve it uses."""

    point: Mapping[str, float]
    chosen: Mapping[str, float]
    max_errors: Mapping[str, float]
    ok_points: int
    solved_points: int
    unsolved: Sequence[Mapping[str, float]]
    trimmed_lift_curve: Mapping[str, np.ndarray]


@dataclass(frozen=True, eq=False)
class TrajectoryNumbers(Numbers):
    """S2Q4: a trim flown by the non-linear model: how far each state drifted (absolute and relative to
    its value), the distance flown (m) and whether the integration succeeded."""

    point: Mapping[str, float]
    drift: Mapping[str, float]
    relative_drift: Mapping[str, float]
    distance_m: float
    success: bool


@dataclass(frozen=True, eq=False)
class EigenvalueMapNumbers(Numbers):
    """S2Q5: the trim statuses over the seed's 160-point grid, the unstable points, the trends of the modes
    with each parameter, A4 and B4 at the ``point``, and how Lanchester's and A4's phugoid periods scale with altitude."""

    status_counts: Mapping[str, int]
    unstable_points: int
    trends: Sequence[Mapping[str, Any]]
    point: Mapping[str, float]
    A4: np.ndarray
    B4: np.ndarray
    lanchester_altitude_ratio: float
    phugoid_altitude_ratio: float


# --- Session 3: responses, modes, handling and feedback -------------------------------------------


@dataclass(frozen=True, eq=False)
class PhugoidResponseNumbers(Numbers):
    """S3Q1: the phugoid period from A4, A5 and the non-linear simulation and Lanchester's (s), each
    linear model's error against the simulation, and the phugoid eigenvalue of A4."""

    point: Mapping[str, float]
    period_a4_s: float
    period_a5_s: float
    period_sim_s: float
    lanchester_s: float
    error_a4: Mapping[str, float]
    error_a5: Mapping[str, float]
    summary: Mapping[str, Any]
    phugoid_eigenvalue: complex


@dataclass(frozen=True, eq=False)
class ShortPeriodResponseNumbers(Numbers):
    """S3Q2: A4's error on the first 10 s, and the short period's ω_n (rad/s), ζ, period and time to half (s)."""

    point: Mapping[str, float]
    error_a4: Mapping[str, float]
    sp_wn: float
    sp_zeta: float
    sp_period: float
    sp_t_half: float


@dataclass(frozen=True, eq=False)
class OtherTrimNumbers(Numbers):
    """S3Q3: a linear model used away from its trim: the ``other`` trim, the start incidences (rad), and the
    errors of each pairing of trim, start and model."""

    point: Mapping[str, float]
    other: Mapping[str, float]
    alpha_start_rad: float
    alpha_start_first_trim_rad: float
    error_own_trim: Mapping[str, float]
    error_wrong_trim: Mapping[str, float]
    error_wrong_trim_own_start: Mapping[str, float]
    error_own_trim_a4: Mapping[str, float]


@dataclass(frozen=True, eq=False)
class ModalFormNumbers(Numbers):
    """S3Q4: stability and its margin, the Kalman ranks (δ_PHR alone, both inputs), the modal form's
    residual, the real modal matrix, its basis T, the eigenvalues and the blocks (one per mode)."""

    point: Mapping[str, float]
    stable: bool
    margin: float
    kalman_rank_phr: int
    kalman_rank_both: int
    modal_residual: float
    A_modal: np.ndarray
    T: np.ndarray
    eigenvalues: np.ndarray
    blocks: Sequence[Mapping[str, Any]]


@dataclass(frozen=True, eq=False)
class ModeShapeNumbers(Numbers):
    """S3Q4, the shapes: each oscillatory mode's eigenvector of A4 and A5 (θ = 1 rad, phase 0) and the
    periods (s) (:meth:`flightdyn.analysis.mode_shapes.ModeShapes.to_record`)."""

    point: Mapping[str, float]
    shapes: Mapping[str, Mapping[str, Any]]
    periods: Mapping[str, float]
    shapes_a5: Mapping[str, Mapping[str, Any]]


@dataclass(frozen=True, eq=False)
class ModesAloneNumbers(Numbers):
    """S3Q4, each mode alone on the non-linear model: the amplitude (rad), the runs' series, the leak into
    the other mode, and the modal coordinates the wind shear of Q1 starts."""

    point: Mapping[str, float]
    amplitude_rad: float
    series: Mapping[str, Mapping[str, np.ndarray]]
    leak: Mapping[str, float]
    wind_shear_dalpha_rad: float
    wind_shear_start: Mapping[str, float]


@dataclass(frozen=True, eq=False)
class HandlingNumbers(Numbers):
    """S3Q5, MIL-F-8785C over the ok points: the level counts per criterion and model, the points failing
    Level 1 and those the feedback brings to it, the thrust-limited points, the stabiliser-rate check and
    the open- and closed-loop levels of A5 (:class:`~flightdyn.qualities.handling.HandlingLevels`)."""

    category: str
    level_counts: Mapping[str, Mapping[str, int]]
    criteria_counts: Mapping[str, Mapping[str, Mapping[str, int]]]
    fail_level1: int
    brought_to_level1: Mapping[str, int]
    ok_points: int
    thrust_limited_points: int
    thrust_limited_failing: Mapping[str, int]
    stabiliser_rate: Mapping[str, float]
    summary: Mapping[str, Mapping[str, Mapping[str, int]]]
    open_loop_levels: HandlingLevels
    closed_loop_levels: HandlingLevels


@dataclass(frozen=True, eq=False)
class FeedbackNumbers(Numbers):
    """S3Q5, the PHR state feedback at the demo point: the gains K, the placement error, the decays of the
    open and closed loops, the altitude mode, A5's closed-loop eigenvalues, the δ_PHR peak (rad), the
    linear model's error against the non-linear one and the levels before and after."""

    point: Mapping[str, float]
    K: np.ndarray
    placement_error: float
    decay_closed: Mapping[str, float]
    decay_open: Mapping[str, float]
    altitude_mode_eigenvalue: complex
    closed_loop_a5_eigenvalues: np.ndarray
    dphr_peak_rad: float
    linear_vs_nonlinear: Mapping[str, float]
    levels_before: int
    levels_after: int
    summary: Mapping[str, Mapping[str, Any]]
    reason: str
    levels_both: Mapping[str, Mapping[str, int]]
    stabiliser_rate: Mapping[str, float]


@dataclass(frozen=True, eq=False)
class FailingPointNumbers(Numbers):
    """S3Q5, a point that fails: its gains, the levels of A4 and A5 open and closed, the closed-loop
    eigenvalues, the θ decays, the trim δ_PHR (deg) and whether it is outside the travel, the rate-limited
    run's numbers and the loop through the elevator."""

    point: Mapping[str, float]
    K: np.ndarray
    sp_zeta_open: float
    levels: Mapping[str, Mapping[str, int]]
    closed_loop_a4: np.ndarray
    closed_loop_a5: np.ndarray
    decay_theta: Mapping[str, float]
    trim_dphr_deg: float
    trim_outside_travel: bool
    rate_saturated: bool
    time_at_rate_limit_s: float
    dphr_peak_deg: float
    theta_peak_limited_deg: float
    theta_peak_ideal_deg: float
    elevator: Mapping[str, Any]
    summary: Mapping[str, Mapping[str, Any]]
    rate_limit_deg_s: float


@dataclass(frozen=True, eq=False)
class RobustnessNumbers(Numbers):
    """S3Q6: one gain against a schedule over the grid: the single gain, the schedule's nodes, the level
    counts of each, the points at Level 1 on both models and the stabiliser saturations."""

    point: Mapping[str, float]
    K_single: np.ndarray
    schedule_nodes: Mapping[str, Sequence[float]]
    schedule_filled_nodes: int
    counts: Mapping[str, Mapping[str, Mapping[str, int]]]
    level_1_both: Mapping[str, int]
    saturation: Mapping[str, Mapping[str, float]]
    limits: str
    summary: Mapping[str, Mapping[str, int]]


# --- The level turn (Document 001) ----------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class SeedTablesNumbers(Numbers):
    """T1: the seed's turn tables recomputed, and how many cells change with the seed's g."""

    changed_cells: int
    tables: Mapping[str, Mapping[str, Any]]


@dataclass(frozen=True, eq=False)
class RuleErrorNumbers(Numbers):
    """T2: one row per rule of thumb: the share of the domain within 5 % and 10 %, and its largest error
    where the seed means it and over the whole domain."""

    rules: Sequence[Mapping[str, Any]]


@dataclass(frozen=True, eq=False)
class TurnLimitsNumbers(Numbers):
    """T3: the aircraft's steepest level turn at the ``point``: the bank (rad) and what
    limits it, the stall bank, the smallest radius (m), the largest rate (rad/s) and load factor, and the
    grid points the load factor limits."""

    point: Mapping[str, float]
    max_bank_rad: float
    limited_by: str
    stall_bank_rad: float
    min_radius_m: float
    max_rate_radps: float
    max_load_factor: float
    load_factor_limited_points: int


@dataclass(frozen=True, eq=False)
class RateOneNumbers(Numbers):
    """T4: the rate-one turn's rule against the exact bank (deg, keyed by the speed in kt): its largest
    errors on the bank and the radius."""

    bank_max_error: float
    radius_max_error: float
    exact_bank_deg: Mapping[float, float]


@dataclass(frozen=True, eq=False)
class WorkedExamplesNumbers(Numbers):
    """T5: the seed's worked examples, each beside its exact value."""

    examples: Sequence[Mapping[str, Any]]


# --- The flight envelope --------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class EnvelopeNumbers(Numbers):
    """E1: the share of each trim status and handling level over the envelope, its static margin and mass
    coefficient, the steepest turn of the model and inside the real envelope (None where nothing trims, or
    no limits are known), and the share of ok points outside the real envelope."""

    status_share: Mapping[str, float]
    level_share: Mapping[int, float]
    static_margin: float
    mass_coeff: float
    steepest_turn: Mapping[str, float] | None
    steepest_real_turn: Mapping[str, Any] | None
    ok_outside_real_envelope_share: float | None


# --- The model against reality --------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class MissingDataNumbers(Numbers):
    """V0: what the aircraft's file leaves out of the comparison with reality (``missing``: the keys), and
    the validity headline when no OpenAP comparison carries it."""

    missing: Sequence[str]
    summary: Mapping[str, Any] = field(default_factory=dict)


@dataclass(frozen=True, eq=False)
class RealLimitsNumbers(Numbers):
    """V1: the grid, the real limits (M_MO, V_MO, ceiling, load factor) and the status map drawn under them."""

    grid: Mapping[str, Any]
    limits: Mapping[str, Any]
    map: Mapping[str, Any]


@dataclass(frozen=True, eq=False)
class OpenapNumbers(Numbers):
    """V2: the model against OpenAP: the ratios of drag, thrust and L/D, the maximum L/D of each, the
    polars' coefficients, the engine, and the curves drawn."""

    ratios: Mapping[str, Mapping[str, float]]
    ld_max: Mapping[str, float]
    polar: Mapping[str, float]
    engine: Mapping[str, Any]
    summary: Mapping[str, Mapping[str, Any]]
    curves: Mapping[str, Any]


@dataclass(frozen=True, eq=False)
class JsbsimPolesNumbers(Numbers):
    """V3: the modes against JSBSim's, point by point, with the method, the model and the reference."""

    points: Sequence[Mapping[str, float]]
    method: str
    model: str
    jsbsim_points: Sequence[Mapping[str, Any]]
    reference: Mapping[str, Any] | None


@dataclass(frozen=True, eq=False)
class ApproximationsNumbers(Numbers):
    """V4: Lanchester's and the textbook approximations against A4: their ratios' summary, every point,
    and Lanchester's period curve."""

    summary_ratios: Mapping[str, Mapping[str, float]]
    points: pd.DataFrame
    lanchester_curve: Mapping[str, np.ndarray]


#: The class of each study's numbers, by the study's key.
NUMBERS_BY_KEY: Mapping[str, type[Numbers]] = {
    "s1q1": MaxThrustNumbers,
    "s1q2": LiftNumbers,
    "s1q3": PitchMomentNumbers,
    "s1q4": TrimDeflectionNumbers,
    "s1q5": TrimmedLiftNumbers,
    "s1q6": TrimmedPolarNumbers,
    "s1q7": PitchRateNumbers,
    "s2q1": ThrustNeededNumbers,
    "s2q2": TrimVsAltitudeNumbers,
    "s2q3": SmallAlphaNumbers,
    "s2q4": TrajectoryNumbers,
    "s2q5": EigenvalueMapNumbers,
    "s3q1": PhugoidResponseNumbers,
    "s3q2": ShortPeriodResponseNumbers,
    "s3q3": OtherTrimNumbers,
    "s3q4": ModalFormNumbers,
    "s3q4b": ModeShapeNumbers,
    "s3q4c": ModesAloneNumbers,
    "s3q5a": HandlingNumbers,
    "s3q5b": FeedbackNumbers,
    "s3q5c": FailingPointNumbers,
    "s3q6": RobustnessNumbers,
    "t1": SeedTablesNumbers,
    "t2": RuleErrorNumbers,
    "t3": TurnLimitsNumbers,
    "t4": RateOneNumbers,
    "t5": WorkedExamplesNumbers,
    "e1": EnvelopeNumbers,
    "v0": MissingDataNumbers,
    "v1": RealLimitsNumbers,
    "v2": OpenapNumbers,
    "v3": JsbsimPolesNumbers,
    "v4": ApproximationsNumbers,
}
