"""The stabiliser's travel and rate limits under which the PHR feedback is flown.

SPEC decision 6 keeps the PHR unlimited everywhere else in flightdyn (the seed gives no limits).
These limits are for the check the seed does not ask for,
:func:`flightdyn.simulation.limited.simulate_phr_limited`: the same law δ_PHR = δ_PHRe − K (x4 − x4e)
(SPEC decision 11), its command clipped to the stabiliser's travel, moved by a first-order servo
whose speed is clipped to the stabiliser's rate:

    δ_c = clip(δ_PHRe − K (x4 − x4e), δ_min, δ_max)
    dδ/dt = clip((δ_c − δ) / τ, −ṙ, +ṙ)

The servo time constant τ = 0.05 s is ten times faster than the fastest short period of the seed
grid, so that, unsaturated, the loop is the ideal law to within a few per cent of phase. A point
saturates in travel when δ_c was clipped at least once, in rate when the servo speed was.

Limits used (:data:`A320_THS_LIMITS`): the A320's trimmable horizontal stabiliser, 13.5° nose up
to 4° nose down, 0.3°/s in the clean configuration (A318/A319/A320/A321 FCOM, DSC-27-10 and
DSC-27-20, as quoted on Aviation Stack Exchange, question 112385: second-hand). The seed's convention:
a negative δ_PHR is nose up, so the travel is [−13.5°, +4°].

The same loop through the elevator (the C_mel δ_el term of eq. (75), δ_el = 0 in the seed) uses
:data:`A320_ELEVATOR_LIMITS`: what a real aircraft uses for a short-period loop, compared once in
session 3, Q5.

References
----------
Seed 000 eq. (3), §6 Q5; SPEC decisions 6, 7, 11.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np



@dataclass(frozen=True)
class PhrLimits:
    """Travel (rad), rate (rad/s) and servo time constant (s) of the stabiliser, with their source."""

    travel_min: float
    travel_max: float
    rate_max: float
    servo_time_constant: float
    source: str


#: The A320 THS: 13.5° nose up (−) to 4° nose down (+), 0.3°/s clean (FCOM DSC-27-10, DSC-27-20).
A320_THS_LIMITS = PhrLimits(travel_min=float(np.deg2rad(-13.5)), travel_max=float(np.deg2rad(4.0)),
                            rate_max=float(np.deg2rad(0.3)), servo_time_constant=0.05,
                            source="A320 FCOM DSC-27-10/27-20 via aviation.stackexchange.com q. 112385")
#: The same rate limit with the travel lifted: for trims whose δ_PHRe is already outside the THS travel.
A320_THS_RATE_ONLY = PhrLimits(travel_min=-np.inf, travel_max=np.inf, rate_max=A320_THS_LIMITS.rate_max,
                               servo_time_constant=A320_THS_LIMITS.servo_time_constant,
                               source=A320_THS_LIMITS.source)
#: The A320 elevator: 30° nose up (−) to 17° nose down (+) (FCOM DSC-27-20, second-hand: the figures quoted by
#: the flight-control pages of the A320 training material). No public source gives its rate: it is not limited
#: here, and the runs report the rate they ask for (:attr:`~flightdyn.simulation.limited.LimitedRuns.peak_rate`).
#: The servo time constant is the PHR's.
A320_ELEVATOR_LIMITS = PhrLimits(travel_min=float(np.deg2rad(-30.0)), travel_max=float(np.deg2rad(17.0)),
                                 rate_max=np.inf, servo_time_constant=A320_THS_LIMITS.servo_time_constant,
                                 source="A320 FCOM DSC-27-20")
