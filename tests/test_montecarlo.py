"""Monte-Carlo wind shear (issue 5, item 5): seeds, distributions, exclusions, outcomes, files, CLI."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
import xarray as xr

import flightdyn as fd
from flightdyn.qualities.control_design import design_phr_feedback
from flightdyn.core.errors import InputError
from flightdyn.simulation.montecarlo import (
    METRICS,
    Distribution,
    MonteCarloResult,
    monte_carlo,
    parse_distribution,
)
from flightdyn.plotting.montecarlo import monte_carlo_figure
from flightdyn.simulation.trajectory import wind_shear

COND = dict(altitude=8000.0, mach=0.7)
CLI = ["montecarlo", "--aircraft", "A320", "--altitude", "8000", "--mach", "0.7"]


@pytest.fixture(scope="module")
def mc():
    return monte_carlo(fd.get_aircraft("A320"), **COND, n_runs=40, seed=5, duration=60.0)


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "flightdyn", *args], capture_output=True, text=True, timeout=120)


# --------------------------------------------------------------------------------------------
# Distributions


@pytest.mark.parametrize("text, kind, params", [
    ("normal(2, 0.5)", "normal", (2.0, 0.5)),
    ("  Normal( 2 ,0.5 ) ", "normal", (2.0, 0.5)),
    ("uniform(0.1,1)", "uniform", (0.1, 1.0)),
    ("lognormal(0, 0.25)", "lognormal", (0.0, 0.25)),
    ("truncnormal(0.5, 0.3, 0.1, 1)", "truncnormal", (0.5, 0.3, 0.1, 1.0)),
    ("constant(3)", "constant", (3.0,)),
    ("2.5", "constant", (2.5,)),
    (0.3, "constant", (0.3,)),
], ids=["normal", "spaces-case", "uniform", "lognormal", "truncnormal", "constant", "number-text", "number"])
def test_parse_distribution(text, kind, params):
    d = parse_distribution(text)
    assert (d.kind, d.params) == (kind, params)
    assert parse_distribution(str(d)) == d and parse_distribution(d) == d


@pytest.mark.parametrize("text, fragment", [
    ("normall(2, 0.5)", "unknown distribution 'normall'"),
    ("normal(2)", "takes 2 parameter"),
    ("normal(2, 0)", "sigma = 0 must be > 0"),
    ("uniform(1, 0.1)", "low = 1 must be below high = 0.1"),
    ("uniform(a, b)", "must be numbers"),
    ("normal(nan, 1)", "finite"),
    ("truncnormal(0, 1, 2, 1)", "low = 2 must be below"),
    ("two", "not understood"),
    (True, "must be"),
    ([1, 2], "must be"),
])
def test_bad_distributions_are_refused_in_one_line(text, fragment):
    with pytest.raises(InputError, match=fragment) as info:
        parse_distribution(text, name="w_h (m/s)")
    assert "\n" not in str(info.value) and "w_h (m/s)" in str(info.value)


def test_samples_follow_their_distribution():
    rng = np.random.default_rng(0)
    n = 200_000
    x = parse_distribution("normal(2, 0.5)").sample(rng, n)
    assert x.mean() == pytest.approx(2.0, abs=0.01) and x.std() == pytest.approx(0.5, abs=0.01)
    u = parse_distribution("uniform(0.1, 0.5)").sample(rng, n)
    assert u.min() >= 0.1 and u.max() < 0.5 and u.mean() == pytest.approx(0.3, abs=0.002)
    ln = parse_distribution("lognormal(0, 0.25)").sample(rng, n)
    assert ln.min() > 0 and np.log(ln).std() == pytest.approx(0.25, abs=0.005)
    t = parse_distribution("truncnormal(0.9, 0.3, 0.1, 1)").sample(rng, n)
    assert t.min() >= 0.1 and t.max() <= 1.0
    from scipy.stats import truncnorm

    assert t.mean() == pytest.approx(truncnorm.mean((0.1 - 0.9) / 0.3, (1 - 0.9) / 0.3, loc=0.9, scale=0.3), abs=0.002)
    assert (parse_distribution(4.0).sample(rng, 3) == 4.0).all()


# --------------------------------------------------------------------------------------------
# Reproducibility


def test_same_seed_same_numbers_different_seed_different(mc):
    again = monte_carlo(fd.get_aircraft("A320"), **COND, n_runs=40, seed=5, duration=60.0)
    xr.testing.assert_identical(mc.data, again.data)
    other = monte_carlo(fd.get_aircraft("A320"), **COND, n_runs=40, seed=6, duration=60.0)
    for name in ("w_h", "mass_coeff", "static_margin"):
        assert not np.array_equal(mc.data[name].values, other.data[name].values)
    assert not np.array_equal(mc.data["peak_load_factor"].values, other.data["peak_load_factor"].values)


def test_each_input_has_its_own_stream(mc):
    """Changing the gust distribution does not change the masses and centres of gravity drawn."""
    other = monte_carlo(fd.get_aircraft("A320"), **COND, n_runs=40, seed=5, w_h="uniform(1, 3)", feedback="off", duration=5.0)
    np.testing.assert_array_equal(other.data["mass_coeff"].values, mc.data["mass_coeff"].values)
    np.testing.assert_array_equal(other.data["static_margin"].values, mc.data["static_margin"].values)
    assert not np.array_equal(other.data["w_h"].values, mc.data["w_h"].values)
    # The draws are numpy's default_rng on streams spawned from SeedSequence(seed).
    streams = [np.random.default_rng(s) for s in np.random.SeedSequence(5).spawn(3)]
    np.testing.assert_array_equal(mc.data["w_h"].values, streams[0].normal(2, 0.5, 40))


# --------------------------------------------------------------------------------------------
# Outcomes against the single-trajectory reference


def test_outcomes_equal_the_single_trajectory_reference(mc):
    """Three runs flown again one by one with flightdyn.simulation.trajectory (solve_ivp, rtol=1e-10)."""
    for i in (0, 17, 33):
        run = mc.data.isel(run=i)
        tr = fd.trim("A320", **COND, static_margin=float(run["static_margin"]), mass_coeff=float(run["mass_coeff"]))
        assert tr.alpha == float(run["trim_alpha"])
        k = design_phr_feedback(tr).K
        np.testing.assert_allclose(run["K"].values, k, rtol=1e-7, atol=1e-9)
        for mode, gain in (("off", None), ("on", k)):
            ref = wind_shear(tr, w_h=float(run["w_h"]), duration=60.0, dt=0.005, feedback=gain)
            out = run.sel(feedback=mode)
            nz = ref["n_z"].values
            peak_alpha = np.abs(ref["alpha"].values - tr.alpha).max()
            assert float(out["peak_alpha_excursion"]) == pytest.approx(peak_alpha, rel=1e-9)
            # The reference is sampled every 5 ms: its peaks are low by up to ~(ω dt)²/8.
            assert abs(float(out["peak_load_factor"]) - nz.max()) < 2e-4 * (nz.max() - nz.min())
            assert abs(float(out["min_load_factor"]) - nz.min()) < 2e-4 * (nz.max() - nz.min())
            assert float(out["min_load_factor"]) <= nz.min() + 1e-9
            dphr = np.abs(ref["dphr"].values - tr.dphr).max()
            assert float(out["peak_dphr_excursion"]) == pytest.approx(dphr, rel=2e-4, abs=1e-15)
    # The feedback damps the load-factor dip of the open loop on every run.
    assert (mc.data["min_load_factor"].sel(feedback="on") > mc.data["min_load_factor"].sel(feedback="off")).all()


def test_counts_quantiles_and_summary(mc):
    assert mc.feedback == ("off", "on") and mc.n_runs == 40 and mc.status_counts["ok"] == 40
    assert mc.counts("off") == {"flown": 40, "left_domain": 0, "airspeed": 0, "alpha": 0, "altitude": 0,
                                "non-finite": 0}
    assert mc.counts("on")["design_failed"] == 0
    q = mc.quantiles([0.0, 0.5, 1.0])
    on = mc.data["peak_load_factor"].sel(feedback="on").values
    np.testing.assert_allclose(q["peak_load_factor"].sel(feedback="on").values, [on.min(), np.median(on), on.max()])
    assert q["peak_alpha_excursion"].attrs["units"] == "rad"
    doc = mc.summary()
    json.dumps(doc, allow_nan=False)
    assert doc["runs"] == 40 and doc["seed"] == 5 and set(doc["feedback"]) == {"off", "on"}
    assert set(doc["feedback"]["on"]["distributions"]) == {"peak_alpha_excursion_rad", "peak_load_factor",
                                                            "min_load_factor", "peak_dphr_excursion_rad"}
    with pytest.raises(InputError):
        mc.quantiles([1.5])


def test_runs_without_equilibrium_are_counted_and_not_flown():
    res = monte_carlo(fd.get_aircraft("A320"), altitude=11000.0, mach=0.5, n_runs=30, seed=2, mass_coeff="normal(0.8, 0.4)",
                      feedback="on", duration=20.0)
    counts = res.status_counts
    assert sum(counts.values()) == 30 and 0 < counts["no-equilibrium"] < 30
    flown = res.data["flown"].sel(feedback="on").values
    trimmed = np.isin(res.data["trim_status"].values, ["ok", "thrust-limited", "idle-limited"])
    assert not flown[~trimmed].any()
    assert np.isnan(res.data["peak_load_factor"].sel(feedback="on").values[~trimmed]).all()
    assert (res.data["exit_reason"].sel(feedback="on").values[~trimmed] == "not flown").all()
    assert res.counts("on")["flown"] + res.counts("on")["design_failed"] == res.n_trimmed
    # k_m is clipped to [0.1, 1] and the clipped draws are counted.
    km = res.data["mass_coeff"].values
    assert km.min() >= 0.1 and km.max() <= 1.0
    assert res.summary()["clipped"]["mass_coeff"] == int(res.data["mass_coeff_clipped"].sum()) > 0
    with pytest.raises(InputError):
        res.counts("off")


def test_runs_that_leave_the_domain_are_counted():
    res = monte_carlo(fd.get_aircraft("A320"), altitude=10990.0, mach=0.75, n_runs=20, seed=4, w_h="normal(3, 1)", feedback="off",
                      duration=120.0)
    counts = res.counts("off")
    assert counts["left_domain"] == counts["altitude"] > 0
    left = res.data["left_domain"].sel(feedback="off").values
    assert np.isfinite(res.data["exit_time"].sel(feedback="off").values[left]).all()
    assert np.isnan(res.data["exit_time"].sel(feedback="off").values[~left]).all()


# --------------------------------------------------------------------------------------------
# Files


def test_netcdf_and_figure(mc, tmp_path):
    path = tmp_path / "mc.nc"
    mc.to_netcdf(path)
    back = xr.load_dataset(path, engine="h5netcdf")
    np.testing.assert_array_equal(back["peak_load_factor"].values, mc.data["peak_load_factor"].values)
    np.testing.assert_array_equal(back["flown"].values.astype(bool), mc.data["flown"].values)
    assert back.attrs["seed"] == 5 and back.attrs["w_h_mps"] == "normal(2, 0.5)"
    assert back["peak_alpha_excursion"].attrs["units"] == "rad"
    with pytest.raises(InputError, match=".nc"):
        mc.to_netcdf(tmp_path / "mc.csv")
    fig = monte_carlo_figure(mc, path=tmp_path / "mc.png")
    assert (tmp_path / "mc.png").stat().st_size > 10_000
    width, height = fig.get_size_inches()
    assert width / height == pytest.approx(16 / 9)
    labels = [ax.get_xlabel() for ax in fig.axes]
    assert "peak |Δα| (deg)" in labels and all("(" in label for label in labels)
    with pytest.raises(InputError):
        monte_carlo_figure("mc")


# --------------------------------------------------------------------------------------------
# Bad input


@pytest.mark.parametrize("kwargs", [
    dict(n_runs=0), dict(n_runs=2.5), dict(n_runs=True), dict(seed=-1), dict(seed=1.0), dict(feedback="maybe"),
    dict(w_h="gauss(2, 1)"), dict(mass_coeff="uniform(1, 0)"), dict(altitude=12000.0), dict(mach=1.2),
    dict(altitude=[3000.0, 4000.0]), dict(duration=0.0), dict(dt=-0.1), dict(category="D"), dict(aircraft="A380"),
], ids=lambda kw: "-".join(kw))
def test_bad_input_raises_input_error(kwargs):
    args = dict(aircraft="A320", **COND, n_runs=3, seed=1, duration=1.0) | kwargs
    with pytest.raises(InputError):
        monte_carlo(args.pop("aircraft"), **args)


def test_unknown_keywords_and_positional_options_are_rejected():
    with pytest.raises(TypeError):
        monte_carlo(fd.get_aircraft("A320"), **COND, n_runs=3, seed=1, wind=2.0)
    with pytest.raises(TypeError):
        monte_carlo(fd.get_aircraft("A320"), 8000.0, 0.7, 3, 1)


def test_result_is_a_frozen_named_result(mc):
    assert isinstance(mc, MonteCarloResult) and isinstance(mc.distributions["w_h"], Distribution)
    with pytest.raises(AttributeError):
        mc.seed = 3
    assert set(METRICS) <= set(mc.data.data_vars)


# --------------------------------------------------------------------------------------------
# Command line


def test_cli_json_is_reproducible_and_writes_files(tmp_path):
    args = [*CLI, "--runs", "12", "--seed", "3", "--duration", "30", "--wind-shear", "normal(2,0.5)",
            "--out", str(tmp_path / "mc.nc"), "--figure", str(tmp_path / "mc.png"), "--json"]
    first = run_cli(*args)
    assert first.returncode == 0, first.stderr
    doc = json.loads(first.stdout)
    assert doc["runs"] == 12 and doc["seed"] == 3 and doc["aircraft"] == "A320"
    assert doc["files"] == {"netcdf": str(tmp_path / "mc.nc"), "figure": str(tmp_path / "mc.png")}
    assert (tmp_path / "mc.nc").exists() and (tmp_path / "mc.png").exists()
    assert doc["feedback"]["off"]["flown"] == 12 and "design_failed" in doc["feedback"]["on"]
    api = monte_carlo(fd.get_aircraft("A320"), **COND, n_runs=12, seed=3, duration=30.0)
    assert doc["feedback"]["on"]["distributions"]["peak_load_factor"] == \
        api.quantiles()["peak_load_factor"].sel(feedback="on").values.tolist()
    second = run_cli(*args)
    assert second.stdout == first.stdout


def test_cli_table():
    proc = run_cli(*CLI, "--runs", "8", "--seed", "1", "--duration", "20", "--feedback", "off",
                   "--mass-coeff", "0.5", "--static-margin", "uniform(0.2, 0.3)")
    assert proc.returncode == 0, proc.stderr
    out = proc.stdout
    assert "Monte-Carlo wind shear: A320" in out and "peak |Δα| (deg)" in out and "median" in out
    assert "constant(0.5)" in out and " on " not in out.split("quantity")[1]


@pytest.mark.parametrize("extra, fragment", [
    (["--runs", "0"], "number of runs = 0"),
    (["--seed", "x"], "seed 'x' is not a whole number"),
    (["--wind-shear", "normal(2)"], "takes 2 parameter"),
    (["--feedback", "sometimes"], "invalid choice"),
    (["--out", "mc.csv"], "the suffix must be .nc"),
    (["--duration", "-3"], "duration"),
], ids=["runs", "seed", "distribution", "feedback", "out", "duration"])
def test_cli_bad_input_exits_2_with_one_line(extra, fragment):
    proc = run_cli(*CLI, "--runs", "2", *extra)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0] and "Traceback" not in proc.stderr
