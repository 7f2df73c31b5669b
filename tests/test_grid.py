"""trim_grid: the seed grid, attributes, point-by-point equality with trim, files."""

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.analysis.grid import read_grid, write_grid

SEED_DIMS = {"aircraft": 6, "altitude": 8, "mach": 5, "static_margin": 2, "mass_coeff": 2, "eig": 4}


def test_seed_grid_shape_and_attributes(seed_grid):
    assert dict(seed_grid.sizes) == SEED_DIMS
    assert list(seed_grid.aircraft.values) == ["A320", "B737-800", "A319", "A321", "B737-700", "B737-300"]
    np.testing.assert_array_equal(seed_grid.altitude, np.arange(3000, 10001, 1000))
    for name, var in seed_grid.data_vars.items():
        assert "long_name" in var.attrs, name
        if var.dtype.kind in "fc":
            assert "units" in var.attrs, name
    assert seed_grid.eigenvalues.dtype.kind == "c"


def test_statuses_and_residuals(seed_grid):
    counts = fd.status_counts(seed_grid)
    assert sum(counts.values()) == 960
    assert counts["no-equilibrium"] > 0  # the seed's own grid has points with no level equilibrium
    ok = seed_grid.status.isin(["ok", "thrust-limited"])
    assert float(seed_grid.residual.where(ok).max()) < 1e-9
    assert bool(np.isnan(seed_grid.alpha.where(~ok)).all())
    status = seed_grid.status.values
    dth = seed_grid.dth.values
    assert np.all((dth[status == "ok"] >= 0) & (dth[status == "ok"] <= 1))
    assert np.all(dth[status == "thrust-limited"] > 1)


def test_same_numbers_as_trim_point_by_point(seed_grid):
    rng = np.random.default_rng(7)
    for _ in range(25):
        idx = {d: int(rng.integers(SEED_DIMS[d])) for d in ("aircraft", "altitude", "mach", "static_margin", "mass_coeff")}
        p = seed_grid.isel(idx)
        tr = fd.trim(str(p.aircraft.values), altitude=float(p.altitude), mach=float(p.mach),
                     static_margin=float(p.static_margin), mass_coeff=float(p.mass_coeff))
        assert tr.status == str(p.status.values)
        if tr.success:
            assert tr.alpha == pytest.approx(float(p.alpha), rel=1e-12)
            assert tr.dth == pytest.approx(float(p.dth), rel=1e-12)
            md = fd.modes(fd.linearize(tr))
            assert md.short_period.wn == pytest.approx(float(p.sp_wn), rel=1e-10)
            assert md.phugoid.period == pytest.approx(float(p.ph_period), rel=1e-10)
            assert md.phugoid.zeta == pytest.approx(float(p.ph_zeta), rel=1e-8)


def test_custom_axes_and_errors():
    ds = fd.trim_grid("A320", altitude=[5000.0], mach=[0.5, 0.6], static_margin=[0.3], mass_coeff=[0.5])
    assert ds.status.shape == (1, 1, 2, 1, 1)
    with pytest.raises(fd.InputError, match="Mach"):
        fd.trim_grid("A320", mach=[0.5, 1.2])
    with pytest.raises(fd.InputError, match="k_m"):
        fd.trim_grid("A320", mass_coeff=[0.0])
    with pytest.raises(fd.InputError, match="repeated"):
        fd.trim_grid("A320", mach=[0.5, 0.5])
    with pytest.raises(fd.InputError, match="unknown aircraft"):
        fd.trim_grid(["A320", "Concorde"])


def test_netcdf_and_csv_round_trip(tmp_path):
    ds = fd.trim_grid("B737-300")
    write_grid(ds, tmp_path / "g.nc")
    back = read_grid(tmp_path / "g.nc")
    np.testing.assert_array_equal(back.eigenvalues.values, ds.eigenvalues.values)
    np.testing.assert_array_equal(back.status.values, ds.status.values)
    write_grid(ds, tmp_path / "g.csv")
    import pandas as pd

    table = pd.read_csv(tmp_path / "g.csv")
    assert len(table) == 160 and {"status", "alpha", "eigreal0", "eigimag3"} <= set(table.columns)
    with pytest.raises(fd.InputError, match="suffix"):
        write_grid(ds, tmp_path / "g.txt")


def test_assembled_dataset_is_the_one_of_xarrays_public_constructor():
    """grid_dataset assembles the Dataset directly (no merge): the same as xarray.Dataset(...) would build."""
    import xarray as xr

    from flightdyn.analysis.grid import assemble_dataset

    for ds in (fd.trim_grid(["A320", "A321"], altitude=[3000.0, 9000.0], mach=[0.5, 0.7]),
               fd.trim_grid("A319", altitude=[5000.0], mach=[0.6], static_margin=[0.3], include_matrices=True)):
        coords = {name: ds[name].values for name in ds.dims if name in ds.coords}
        public = xr.Dataset({k: (v.dims, v.values, v.attrs) for k, v in ds.data_vars.items()},
                            coords={k: (k, v, ds[k].attrs) for k, v in coords.items()}, attrs=ds.attrs)
        assert ds.identical(public)
        again = assemble_dataset({k: ds[k].variable for k in ds.data_vars}, coords,
                                 {k: ds[k].attrs for k in coords}, ds.attrs)
        assert again.identical(public) and list(again.data_vars) == list(ds.data_vars)
        assert dict(again.sizes) == dict(ds.sizes)


def test_assembled_dataset_without_the_direct_constructor(monkeypatch):
    from flightdyn.analysis import grid

    ds = fd.trim_grid("A320", altitude=[3000.0, 9000.0], mach=[0.5, 0.7])
    monkeypatch.setattr(grid, "_CONSTRUCT_DIRECT", None)
    assert fd.trim_grid("A320", altitude=[3000.0, 9000.0], mach=[0.5, 0.7]).identical(ds)
