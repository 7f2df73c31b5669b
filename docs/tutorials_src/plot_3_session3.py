"""
Session 3: responses, handling qualities and feedback
=====================================================

The wind-shear response of the non-linear and linear models (phugoid over 240 s, short period
over 10 s), a linear model used away from its trim, the modal form, the handling qualities
(MIL-F-8785C) and a state feedback on the PHR. The figures are the report's third section for
the A320 (:mod:`flightdyn.studies.session3`).
"""

# %%
# A wind-shear response
# ---------------------
# A vertical gust W_h = 2 m/s changes α by atan(W_h / V_a) at t = 0; the controls stay at trim.
import flightdyn as fd
from flightdyn.simulation.trajectory import wind_shear

tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
run = wind_shear(tr, duration=240.0)
print(run.success, run.message)
run.data

# %%
# Handling qualities of this point
# --------------------------------
from flightdyn.qualities.handling import handling_from_trim

levels = handling_from_trim(tr)
print(f"category {levels.category}: overall Level {levels.overall} "
      f"(phugoid {levels.phugoid}, short-period damping {levels.sp_damping}, frequency {levels.sp_frequency}); "
      f"CAP = {levels.cap:.3f}, n/α = {levels.n_alpha:.2f}")

# %%
# The figures of the report
# -------------------------
# One function of :mod:`flightdyn.studies.session3` per question; the trim point is the one the
# report chooses on the grid.
from flightdyn.studies import session3

ac = fd.get_aircraft("A320")  # names are resolved once, here; every study takes the Aircraft

# %%
# Q1 — wind-shear response over 240 s, non-linear against A4 and the 5-state model: the phugoid:
q1 = session3.q1_phugoid(ac)
print(q1.finding())
q1.plot()

# %%
# Q2 — the same over 10 s: the short period:
q2 = session3.q2_short_period(ac)
print(q2.finding())
q2.plot()

# %%
# Q3 — a linear model used away from its trim point:
q3 = session3.q3_other_trim(ac)
print(q3.finding())
q3.plot()

# %%
# Q4 — modal form, stability and controllability:
q4 = session3.q4_modal_form(ac)
print(q4.finding())
q4.plot()

# %%
# Q5 — handling qualities (MIL-F-8785C, category B) on the 160 points:
q5 = session3.q5_handling(ac)
print(q5.finding())
q5.plot()

# %%
# Q5 — a state feedback on the PHR, proven on the non-linear model:
q6 = session3.q5_feedback(ac)
print(q6.finding())
q6.plot()
