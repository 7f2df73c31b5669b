"""Chunked, dask-backed and distributed grids give the in-memory numbers; envelope maps agree with trims."""

import subprocess
import sys

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.envelope import envelope_maps
from flightdyn.analysis.grid import block_shape, read_grid

AXES = dict(altitude=np.linspace(0, 11000, 12), mach=np.linspace(0.3, 0.85, 7), static_margin=[0.1, 0.6],
            mass_coeff=[0.1, 0.55, 1.0])


def assert_same(a, b):
    assert set(a.data_vars) == set(b.data_vars)
    for name in a.data_vars:
        x, y = a[name].values, b[name].values
        assert x.dtype == y.dtype, name
        assert np.array_equal(x, y, equal_nan=x.dtype.kind in "fc"), name


@pytest.fixture(scope="module")
def reference():
    return fd.trim_grid(["A320", "B737-300"], **AXES, chunk_points=10**9)


@pytest.mark.parametrize("chunk", [1, 7, 37, 500])
def test_chunked_equals_in_memory_bit_for_bit(reference, chunk):
    seen = []
    ds = fd.trim_grid(["A320", "B737-300"], **AXES, chunk_points=chunk, progress=lambda done, total: seen.append(done))
    assert_same(ds, reference)
    assert seen[-1] == reference.status.size and seen == sorted(seen)


def test_block_shape():
    assert block_shape((1, 100, 100, 10, 10), 50_000) == (1, 5, 100, 10, 10)
    assert block_shape((6, 8, 5, 2, 2), 10**6) == (6, 8, 5, 2, 2)
    assert block_shape((2, 3, 4), 1) == (1, 1, 1)
    for sizes in ((3, 7, 11, 2, 5), (1, 1000, 3, 1, 1)):
        for chunk in (1, 5, 64, 1000):
            assert int(np.prod(block_shape(sizes, chunk))) <= max(chunk, 1)


def test_dask_backed_is_lazy_and_equal(reference):
    lazy = fd.trim_grid(["A320", "B737-300"], **AXES, chunks={"altitude": 5, "mach": 3})
    assert lazy.alpha.chunks is not None  # dask-backed
    assert_same(lazy.compute(scheduler="threads"), reference)


@pytest.mark.slow
def test_distributed_local_cluster_two_workers(reference):
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        ds = fd.trim_grid(["A320", "B737-300"], **AXES, chunks={"altitude": 4, "aircraft": 1}).compute()
    assert_same(ds, reference)


@pytest.mark.slow
def test_cli_sweep_dask_local_equals_in_memory(tmp_path):
    args = ["sweep", "--aircraft", "A319", "--altitude", "0:11000:1000", "--mach", "0.3:0.8:0.1", "--chunk-size", "40"]
    for name, extra in (("mem.nc", []), ("dask.nc", ["--dask", "local"])):
        proc = subprocess.run([sys.executable, "-m", "flightdyn", *args, *extra, "--out", str(tmp_path / name)],
                              capture_output=True, text=True, timeout=300)
        assert proc.returncode == 0, proc.stderr
    assert_same(read_grid(tmp_path / "dask.nc"), read_grid(tmp_path / "mem.nc"))


def test_bad_chunks():
    with pytest.raises(fd.InputError, match="chunk"):
        fd.trim_grid("A320", chunk_points=0)
    with pytest.raises(fd.InputError, match="unknown dimension"):
        fd.trim_grid("A320", chunks={"speed": 3})
    with pytest.raises(fd.InputError, match="chunk size"):
        fd.trim_grid("A320", chunks={"mach": 0})


def test_envelope_maps_agree_with_trims():
    alt, mach = np.array([1000.0, 6000.0, 11000.0]), np.array([0.3, 0.55, 0.85])
    ds = envelope_maps(fd.get_aircraft("A321"), altitude=alt, mach=mach, static_margin=0.3, mass_coeff=0.7)
    for i, h in enumerate(alt):
        for j, m in enumerate(mach):
            tr = fd.trim("A321", altitude=h, mach=m, static_margin=0.3, mass_coeff=0.7)
            assert ds.status.values[i, j] == tr.status
            if tr.status != "ok":
                assert np.isnan(ds.max_bank.values[i, j])
    ok = ds.status.values == "ok"
    assert np.all(ds.level_overall.values[ok] >= 1) and np.all(ds.level_overall.values[~ok & (ds.status.values == "no-equilibrium")] == 0)
    lim = fd.turn_limits(fd.get_aircraft("A321"), altitude=6000.0, mach=0.55, static_margin=0.3, mass_coeff=0.7)
    assert ds.max_bank.values[1, 1] == pytest.approx(lim.max_bank, abs=1e-6)
