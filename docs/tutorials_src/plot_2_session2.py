"""
Session 2: trim and linearization
=================================

Level-flight trims on the course's grid, their statuses, the small-α method, a non-linear
flight from a trim, and the eigenvalues of A4 over the 160 trim points. The figures are the
report's second section for the A320 (:mod:`flightdyn.studies.session2`).
"""

# %%
# One trim
# --------
# :func:`flightdyn.analysis.trim` solves α, δ_PHR and δ_th for level flight and says whether the point is
# an equilibrium (its status). In a notebook the result displays as a table.
import numpy as np

import flightdyn as fd

tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
tr

# %%
# A batch of points is one call; it displays its shape and its status counts.
batch = fd.trim("A320", altitude=np.array([3000.0, 10000.0])[:, None], mach=np.linspace(0.4, 0.8, 5),
                static_margin=0.2, mass_coeff=1.0)
batch

# %%
# The course's grid
# -----------------
# :func:`flightdyn.trim_grid` solves the 160 points of the grid (8 altitudes x 5 Mach x 2
# static margins x 2 mass coefficients) at once and returns an :class:`xarray.Dataset`.
ds = fd.trim_grid("A320")
print(fd.status_counts(ds))
ds["dth"].sel(static_margin=0.2, mass_coeff=1.0).squeeze("aircraft").round(3).to_pandas()

# %%
# Linear model and modes
# ----------------------
# The exact Jacobians A (6x6) and B (6x2), their rows and columns [V_a, α, θ, q] (A4, B4) and the
# two modes of A4.
lin = fd.linearize(tr)
lin

# %%
md = fd.modes(lin)
md

# %%
# The figures of the report
# -------------------------
# One function of :mod:`flightdyn.studies.session2` per question.
from flightdyn.studies import session2

ac = fd.get_aircraft("A320")  # names are resolved once, here; every study takes the Aircraft

# %%
# Q1 — thrust needed for level flight vs Mach (δ_th > 1: thrust-limited; no point: no equilibrium):
q1 = session2.q1_thrust_needed(ac)
print(q1.finding())
q1.plot()

# %%
# Q2 — trim values α_e, δ_PHRe, δ_th,e vs altitude at M 0.4 and 0.8:
q2 = session2.q2_trim_vs_altitude(ac)
print(q2.finding())
q2.plot()

# %%
# Q3 — the small-α method against the numerical trim:
q3 = session2.q3_small_alpha(ac)
print(q3.finding())
q3.plot()

# %%
# Q4 — non-linear flight from the trim over 100 s (it stays on the trim):
q4 = session2.q4_trajectory(ac)
print(q4.finding())
q4.plot()

# %%
# Q5 — eigenvalues of A4 on the 160 trim points:
q5 = session2.q5_eigenvalues(ac)
print(q5.finding())
q5.plot()
