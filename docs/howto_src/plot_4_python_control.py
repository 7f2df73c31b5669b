"""
A LinearModel in python-control
===============================

:meth:`flightdyn.analysis.linear.LinearModel.to_statespace` hands the linear model of a trim to
`python-control <https://python-control.readthedocs.io>`_ as a ``StateSpace`` with named states
[V_a, α, θ, q] and inputs [dphr, dth]: everything python-control does (poles, damping, step and
frequency responses, pole placement, LQR) then applies.
"""

# %%
import control
import numpy as np

import flightdyn as fd

tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
lin = fd.linearize(tr)
sys = lin.to_statespace()          # order=4: A4, B4; order=5 adds h_G
sys

# %%
# Poles and damping
# -----------------
# ``control.damp`` prints ω_n and ζ of each pole; they match :func:`flightdyn.analysis.modes`.
wn, zeta, poles = control.damp(sys)
md = fd.modes(lin)
print("flightdyn:", round(float(md.short_period.wn), 6), round(float(md.phugoid.wn), 6))

# %%
# Step response to the stabiliser
# --------------------------------
# A -0.1° step of δ_PHR (nose up), over 300 s: the short period settles in seconds, the phugoid
# oscillates slowly.
import matplotlib.pyplot as plt

t = np.linspace(0.0, 300.0, 3001)
response = control.step_response(sys * np.deg2rad(-0.1), T=t, input=0)
fig, axes = plt.subplots(2, 2, figsize=(9, 5), sharex=True)
units = {"V_a": ("m/s", 1.0), "alpha": ("deg", np.rad2deg(1.0)), "theta": ("deg", np.rad2deg(1.0)),
         "q": ("deg/s", np.rad2deg(1.0))}
for ax, name in zip(axes.flat, sys.output_labels):
    unit, scale = units[name]
    ax.plot(response.time, np.squeeze(response.outputs[sys.output_labels.index(name)]) * scale)
    ax.set_ylabel(f"Δ{name} ({unit})")
for ax in axes[-1]:
    ax.set_xlabel("time (s)")
fig.suptitle("A320, 8000 m, M 0.7: step of δ_PHR = -0.1°")
fig.tight_layout()
