"""
Reading the NetCDF output with xarray
=====================================

``flightdyn sweep --out grid.nc`` (or :func:`flightdyn.analysis.grid.write_grid`) writes the grid as
NetCDF4: one variable per quantity on the dimensions (aircraft, altitude, mach, static_margin,
mass_coeff), units in the attributes. Complex eigenvalues are stored as ``_real`` and ``_imag``
parts (NetCDF has no complex type); :func:`flightdyn.analysis.grid.read_grid` puts them back together.
"""

# %%
import tempfile
from pathlib import Path

import xarray as xr

import flightdyn as fd
from flightdyn.analysis.grid import read_grid, write_grid

path = Path(tempfile.mkdtemp()) / "grid.nc"
write_grid(fd.trim_grid(["A320", "B737-800"]), path)   # what `flightdyn sweep --out grid.nc` writes

# %%
# Open it with plain xarray
# -------------------------
ds = xr.open_dataset(path, engine="h5netcdf")
ds

# %%
# Select, reduce, tabulate: the phugoid period of the A320 at m_s = 0.2, k_m = 0.1.
period = ds["ph_period"].sel(aircraft="A320", static_margin=0.2, mass_coeff=0.1)
period.round(1).to_pandas()

# %%
# Count the statuses per aircraft:
ds["status"].to_series().groupby(level="aircraft").value_counts().unstack(fill_value=0)

# %%
# Plot a quantity against altitude, one line per Mach:
ax = ds["sp_wn"].sel(aircraft="B737-800", static_margin=0.2, mass_coeff=1.0).plot.line(x="altitude")
_ = ax[0].axes.set_title("B737-800: short-period natural frequency")

# %%
# :func:`~flightdyn.analysis.grid.read_grid` restores the complex eigenvalues:
full = read_grid(path)
full["eigenvalues"].dtype
