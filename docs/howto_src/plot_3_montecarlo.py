"""
A Monte-Carlo of the wind shear
===============================

:func:`flightdyn.monte_carlo` draws gusts W_h, mass coefficients k_m and static margins m_s,
trims every run, flies the session-3 wind shear open loop and with a PHR feedback designed
per run, in one batched integration. Same seed, same numbers. From the command line:
``flightdyn montecarlo --aircraft A320 --altitude 8000 --mach 0.7 --runs 1000 --seed 1``.

This page uses 40 runs of 60 s so that it runs quickly when the site is built.
"""

# %%
import flightdyn as fd

mc = fd.monte_carlo(fd.get_aircraft("A320"), altitude=8000, mach=0.7, n_runs=40, seed=1, duration=60.0,
                    w_h="normal(2, 0.5)", mass_coeff="uniform(0.1, 1)", static_margin="uniform(0.1, 0.5)")
print(mc.status_counts)
print("open loop:", mc.counts("off"))
print("feedback :", mc.counts("on"))

# %%
# The distributions of the peaks, open loop and with the feedback:
mc.quantiles().to_dataframe().round(4)

# %%
# Every run is in ``mc.data`` (an :class:`xarray.Dataset` with dimensions ``run`` and
# ``feedback``):
import numpy as np
import matplotlib.pyplot as plt

fig, ax = plt.subplots(figsize=(7, 4))
for mode in mc.feedback:
    peak = np.rad2deg(mc.data["peak_alpha_excursion"].sel(feedback=mode))
    ax.scatter(mc.data["w_h"], peak, label=f"feedback {mode}", s=14)
ax.set_xlabel("gust W_h (m/s)")
ax.set_ylabel("peak α excursion (deg)")
_ = ax.legend()
