"""Physical and model constants, each defined once with its seed equation number.

Equation numbers refer to ``seeds/000`` (ENAC, *étude de synthèse*).
"""

from __future__ import annotations

import math

#: Standard gravity, m/s² (§2.1). The turn module takes ``g`` as a parameter instead.
G0 = 9.80665

# --- ISA troposphere, eqs. (18)–(23) ---------------------------------------------------
#: Sea-level temperature, K (18).
T0 = 288.15
#: Temperature lapse rate, K/m (18).
T_H = -0.0065
#: Specific gas constant of dry air, J/(kg K) (19).
R_S = 287.05
#: Sea-level density, kg/m³ (20).
RHO0 = 1.225
#: Ratio of specific heats κ (22).
KAPPA = 1.4
#: Upper limit of the troposphere model, m (§7.2: "jusqu'à 11 km").
ALTITUDE_MAX = 11000.0
#: Lower limit of the trims and grids, m (SPEC decision 18).
ALTITUDE_MIN = 0.0
#: Lowest altitude a simulation flies to, m: the ISA formulas (18)–(23) hold below sea level (ISO 2533 tabulates
#: from −2 000 m), so a response from a trim at sea level that dips below it completes (SPEC decision 18).
ALTITUDE_FLOOR = -500.0

# --- Thrust, eq. (24) ---------------------------------------------------------------------
#: Density exponent of the Mattingly high-bypass turbofan law (24).
THRUST_DENSITY_EXPONENT = 0.6

# --- Aerodynamics, eqs. (59)–(80) ---------------------------------------------------------
#: Downwash gradient dε/dα (60).
DEPSILON_DALPHA = 0.25
#: Zero-lift angle of attack of the wing-body, rad (63).
ALPHA0 = -2.0 * math.pi / 180.0
#: Tail lift gradient with pitch rate C_Ltq (66).
C_LTQ = 1.3
#: Tail arm as a fraction of the fuselage length (67).
TAIL_ARM_FRACTION = 0.5
#: Stall exponent N_stall (68).
N_STALL = 4.2
#: Stall coefficient C_stall (68).
C_STALL = 2e-6
#: Profile drag coefficient C_D0 (72).
C_D0 = 0.025
#: Pitching moment coefficient at zero lift C_m0 (76).
C_M0 = -0.59
#: Elevator effectiveness C_mel (§7.9); δ_el = 0 throughout the seed.
C_MEL = -1.2
#: Fraction of the thin-bar inertia kept in I_yy (15): I_yy = ½ (m L_fus² / 12).
INERTIA_FRACTION = 0.5

#: Knot in m/s and nautical mile in m (aviation units at the edges only).
KNOT = 1852.0 / 3600.0
NAUTICAL_MILE = 1852.0
FOOT = 0.3048
