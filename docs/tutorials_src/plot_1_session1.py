"""
Session 1: the aircraft model
=============================

The first session of the course studies the model itself: the maximum thrust, the lift and the
pitch moment, the trim stabiliser (PHR) deflection and the trimmed polar. This tutorial
evaluates the model functions directly, then draws the six figures of the report's first
section for the A320 (the study functions of :mod:`flightdyn.studies.session1`).
"""

# %%
# The aircraft and its configuration
# ----------------------------------
# An :class:`~flightdyn.model.aircraft.Aircraft` holds the course's tables 1–3; a
# :class:`~flightdyn.model.aircraft.Configuration` adds a static margin m_s and a mass
# coefficient k_m and derives every coefficient of the model (eqs. (8), (15), (60)–(80)).
import numpy as np

import flightdyn as fd

ac = fd.get_aircraft("A320")
ac

# %%
cfg = fd.configure(ac, static_margin=0.2, mass_coeff=0.5)
cfg

# %%
# Maximum thrust, eq. (24)
# ------------------------
# Every model function takes numpy arrays and broadcasts: here two altitudes by five Mach numbers.
from flightdyn.model.atmosphere import density
from flightdyn.model.propulsion import thrust

altitude = np.array([3000.0, 10000.0])[:, None]
mach = np.linspace(0.4, 0.8, 5)
thrust(density(altitude), mach, 1.0, ac.max_thrust) / 1e3  # kN

# %%
# Lift and pitch moment, eqs. (59) and (75)
# -----------------------------------------
# C_L(α, δ_PHR) with the stall term, and C_m(α) for two static margins (q = 0, δ_PHR = 0).
from flightdyn.model.aerodynamics import lift_coefficient, pitch_moment_coefficient, trim_dphr

alpha = np.deg2rad(np.array([0.0, 5.0, 10.0, 15.0]))
print("C_L at δ_PHR = 0:", lift_coefficient(alpha, 0.0, 0.0, 200.0, cfg).round(4))
for ms in (0.2, 1.0):
    c = fd.configure(ac, static_margin=ms, mass_coeff=0.5)
    print(f"C_m at m_s = {ms}:", pitch_moment_coefficient(alpha, 0.0, 0.0, 200.0, c).round(4))

# %%
# The PHR deflection that trims the moment (C_m = 0, q = 0) is linear in α (session 1, Q4):
np.rad2deg(trim_dphr(alpha, 0.0, 200.0, cfg)).round(3)

# %%
# The figures of the report
# -------------------------
# Each question of the session is one function of :mod:`flightdyn.studies.session1`: it returns
# its data, the numbers behind its finding, the finding itself and a figure.
from flightdyn.studies import session1

# %%
# Q1 — maximum thrust vs Mach at 3000 m and 10 000 m, eq. (24):
q1 = session1.q1_max_thrust(ac)
print(q1.finding())
q1.plot()

# %%
# Q2 — lift coefficient vs α for δ_PHR = −30° and +20°; the stall term of eq. (59):
q2 = session1.q2_lift(ac)
print(q2.finding())
q2.plot()

# %%
# Q3 — pitch moment coefficient vs α for four static margins, eq. (75):
q3 = session1.q3_pitch_moment(ac)
print(q3.finding())
q3.plot()

# %%
# Q4 — the PHR deflection that trims C_m = 0, against α, for several static margins and tail volumes:
q4 = session1.q4_trim_dphr(ac)
print(q4.finding())
q4.plot()

# %%
# Q5 — trimmed lift coefficient C_Le vs α_e for m_s = 0.2 and 1:
q5 = session1.q5_trimmed_lift(ac)
print(q5.finding())
q5.plot()

# %%
# Q6 — trimmed polar and maximum lift-to-drag ratio:
q6 = session1.q6_trimmed_polar(ac)
print(q6.finding())
q6.plot()
