"""Handling qualities (SPEC decision 10, MIL-F-8785C Class III): boundaries, n/α and CAP by hand, batching.

The boundary numbers below are typed from SPEC decision 10, independently of the module's table,
and judged by a plain scalar reference (an if/else chain) so that a wrong number or a wrong
comparison in ``flightdyn.qualities.handling`` shows up here.
"""

from __future__ import annotations

import io
import math
from fractions import Fraction

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.core.errors import InputError
from flightdyn.qualities.handling import (
    HandlingLevels,
    MIL_F_8785C_CLASS_III,
    cap,
    check_category,
    equivalent_second_order,
    handling_dataset,
    handling_from_eigenvalues,
    handling_from_grid,
    handling_from_trim,
    handling_levels,
    n_per_alpha,
)
from flightdyn.plotting.handling import cap_chart, short_period_chart

INF = math.inf
# SPEC decision 10 (MIL-F-8785C): (low, high) per level; frequency: (CAP low, CAP high, ω_sp min).
# Level 3 of the frequency is the module's documented reading: Level 2 lower bounds, no upper bound.
SPEC_DAMPING = {
    "A": [(0.35, 1.30), (0.25, 2.00), (0.15, INF)],
    "B": [(0.30, 2.00), (0.20, 2.00), (0.15, INF)],
    "C": [(0.35, 1.30), (0.25, 2.00), (0.15, INF)],
}
SPEC_FREQUENCY = {
    "A": [(0.28, 3.6, 1.0), (0.16, 10.0, 0.6), (0.16, INF, 0.6)],
    "B": [(0.085, 3.6, 0.0), (0.038, 10.0, 0.0), (0.038, INF, 0.0)],
    "C": [(0.16, 3.6, 0.7), (0.096, 10.0, 0.4), (0.096, INF, 0.4)],
}
CATS = ["A", "B", "C"]


def ref_damping(zeta, cat):
    for level, (lo, hi) in enumerate(SPEC_DAMPING[cat], start=1):
        if lo <= zeta <= hi:
            return level
    return 4


def ref_frequency(wn, n_alpha, cat):
    c = wn * wn / n_alpha
    for level, (lo, hi, wmin) in enumerate(SPEC_FREQUENCY[cat], start=1):
        if lo <= c <= hi and wn >= wmin:
            return level
    return 4


def ref_phugoid(zeta, t_double):
    if zeta >= 0.04:
        return 1
    if zeta >= 0.0:
        return 2
    if t_double >= 55.0:
        return 3
    return 4


# Level-1 values of the other criteria, so that one criterion is probed at a time.
GOOD = {"sp_wn": 3.0, "sp_zeta": 0.7, "ph_zeta": 0.1, "ph_t_double": INF, "n_alpha": 9.0}  # CAP = 1


def levels(cat, **kw):
    args = dict(GOOD)
    args.update(kw)
    return handling_levels(category=cat, **args)


def test_table_holds_the_spec_numbers():
    for cat in CATS:
        table = MIL_F_8785C_CLASS_III[cat]
        assert [tuple(b) for b in table["sp_damping"]] == SPEC_DAMPING[cat]
        assert [tuple(b) for b in table["sp_frequency"]] == SPEC_FREQUENCY[cat]
        assert [tuple(p) for p in table["phugoid"]] == [(0.04, 0.0), (0.0, 0.0), (-INF, 55.0)]


@pytest.mark.parametrize("cat", CATS, ids=CATS)
def test_damping_boundaries(cat):
    bounds = sorted({b for band in SPEC_DAMPING[cat] for b in band if math.isfinite(b)})
    probes = []
    for b in bounds:
        probes += [b, np.nextafter(b, -INF), np.nextafter(b, INF), b * (1 - 1e-9), b * (1 + 1e-9)]
    got = levels(cat, sp_zeta=np.array(probes)).sp_damping
    assert got.tolist() == [ref_damping(z, cat) for z in probes]
    # The boundaries are inclusive, and leaving each one changes the level.
    lo1, hi1 = SPEC_DAMPING[cat][0]
    assert levels(cat, sp_zeta=lo1).sp_damping == 1 and levels(cat, sp_zeta=hi1).sp_damping == 1
    assert levels(cat, sp_zeta=np.nextafter(lo1, 0)).sp_damping == 2
    assert levels(cat, sp_zeta=np.nextafter(hi1, INF)).sp_damping == (3 if cat == "B" else 2)
    assert levels(cat, sp_zeta=0.15).sp_damping == 3
    assert levels(cat, sp_zeta=np.nextafter(0.15, 0)).sp_damping == 4
    assert levels(cat, sp_zeta=np.nextafter(2.0, INF)).sp_damping == 3


def exact_cap(value):
    """(ω_sp, n/α) whose quotient ω²/(n/α) rounds exactly to ``value`` (= a/b: ω = a, n/α = a b)."""
    f = Fraction(str(value))
    return float(f.numerator), float(f.numerator * f.denominator)


@pytest.mark.parametrize("cat", CATS, ids=CATS)
def test_cap_boundaries(cat):
    bounds = sorted({b for band in SPEC_FREQUENCY[cat] for b in band[:2] if math.isfinite(b)})
    for b in bounds:
        wn, na = exact_cap(b)
        assert wn * wn / na == b
        for factor in (1.0, 1 - 1e-12, 1 + 1e-12):
            got = levels(cat, sp_wn=wn, n_alpha=na * factor).sp_frequency
            assert got == ref_frequency(wn, na * factor, cat), (b, factor)
    lo1, hi1, _ = SPEC_FREQUENCY[cat][0]
    lo2, hi2, _ = SPEC_FREQUENCY[cat][1]
    for b, at, inside, outside in ((lo1, 1, 1 + 1e-12, 2), (hi1, 1, 1 - 1e-12, 2), (lo2, 2, 1 + 1e-12, 4),
                                   (hi2, 2, 1 - 1e-12, 3)):
        wn, na = exact_cap(b)
        assert levels(cat, sp_wn=wn, n_alpha=na).sp_frequency == at
        # n/α x (1 + ε) lowers the CAP: "outside" is below a lower bound, above an upper one.
        out_factor = 1 + 1e-12 if b in (lo1, lo2) else 1 - 1e-12
        assert levels(cat, sp_wn=wn, n_alpha=na * out_factor).sp_frequency == outside


@pytest.mark.parametrize("cat", ["A", "C"], ids=["A", "C"])
def test_frequency_minimum(cat):
    (_, _, w1), (_, _, w2), _ = SPEC_FREQUENCY[cat]
    for wmin, at, below in ((w1, 1, 2), (w2, 2, 4)):
        na = wmin * wmin  # CAP = 1: inside every band
        assert levels(cat, sp_wn=wmin, n_alpha=na).sp_frequency == at
        assert levels(cat, sp_wn=np.nextafter(wmin, 0), n_alpha=na).sp_frequency == below


def test_category_b_has_no_frequency_minimum():
    assert levels("B", sp_wn=0.1, n_alpha=0.01).sp_frequency == 1  # CAP = 1


@pytest.mark.parametrize("cat", CATS, ids=CATS)
def test_phugoid_boundaries(cat):
    assert levels(cat, ph_zeta=0.04).phugoid == 1
    assert levels(cat, ph_zeta=np.nextafter(0.04, 0)).phugoid == 2
    assert levels(cat, ph_zeta=0.0).phugoid == 2
    assert levels(cat, ph_zeta=-1e-3, ph_t_double=55.0).phugoid == 3
    assert levels(cat, ph_zeta=-1e-3, ph_t_double=np.nextafter(55.0, 0)).phugoid == 4
    zetas = np.array([0.04, 0.0399999, 0.0, -0.01, -0.01])
    t2 = np.array([INF, INF, INF, 55.0 * (1 + 1e-9), 55.0 * (1 - 1e-9)])
    assert levels(cat, ph_zeta=zetas, ph_t_double=t2).phugoid.tolist() == [ref_phugoid(z, t) for z, t in zip(zetas, t2)]


def test_overall_is_the_worst_and_batched():
    rng = np.random.default_rng(3)
    shape = (3, 4, 5)
    wn = rng.uniform(0.3, 6.0, shape)
    zsp = rng.uniform(0.1, 2.3, shape)
    zph = rng.uniform(-0.05, 0.1, shape)
    t2 = np.where(zph < 0, rng.uniform(30, 90, shape), INF)
    na = rng.uniform(2.0, 60.0, shape)
    for cat in CATS:
        hl = handling_levels(sp_wn=wn, sp_zeta=zsp, ph_zeta=zph, ph_t_double=t2, n_alpha=na, category=cat)
        assert hl.overall.shape == shape
        for idx in np.ndindex(shape):
            expected = (ref_phugoid(zph[idx], t2[idx]), ref_damping(zsp[idx], cat),
                        ref_frequency(wn[idx], na[idx], cat))
            assert (hl.phugoid[idx], hl.sp_damping[idx], hl.sp_frequency[idx]) == expected
            assert hl.overall[idx] == max(expected)


def isa_density(h):
    """ISA troposphere, eqs. (18)–(21), typed here from the seed."""
    t0, lapse, r, g, rho0 = 288.15, -0.0065, 287.05, 9.80665, 1.225
    return rho0 * (1 + lapse * h / t0) ** (-g / (r * lapse) - 1)


def test_n_alpha_and_cap_by_hand_a320():
    tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    lam, lam_t, s, s_t = 9.39, 5.0, 122.44, 31.0  # Table 2
    mass = 0.5 * 39733 + 0.5 * 73500  # eq. (8), Table 3
    slope = lambda ar: math.pi * ar / (1 + math.sqrt(1 + (ar / 2) ** 2))  # noqa: E731  eqs. (61)/(62)
    cl_alpha = slope(lam) + s_t / s * slope(lam_t) * (1 - 0.25)  # eq. (64)
    va = 0.7 * math.sqrt(1.4 * 287.05 * (288.15 - 0.0065 * 8000))
    n_alpha = 0.5 * isa_density(8000) * va**2 * s * cl_alpha / (mass * 9.80665)
    eigs = np.linalg.eigvals(fd.linearize(tr).A4)
    wn_sp = np.abs(eigs).max()
    hl = handling_from_trim(tr)
    assert hl.n_alpha == pytest.approx(n_alpha, rel=1e-12)
    assert hl.cap == pytest.approx(wn_sp**2 / n_alpha, rel=1e-10)
    direct = n_per_alpha(va=va, altitude=8000.0, wing_area=s, mass=mass, cl_alpha=cl_alpha)
    assert direct == pytest.approx(n_alpha, rel=1e-14)
    assert cap(wn_sp, n_alpha) == pytest.approx(wn_sp**2 / n_alpha, rel=1e-14)
    assert 14.0 < n_alpha < 18.0 and 0.085 < hl.cap < 3.6


def test_a320_chosen_point_levels_category_b():
    tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    hl = handling_from_trim(tr, category="B")
    md = fd.modes(fd.linearize(tr))
    assert (hl.phugoid, hl.sp_damping, hl.sp_frequency, hl.overall) == (1, 1, 1, 1)
    assert hl.sp_zeta == pytest.approx(md.short_period.zeta, rel=1e-9)
    assert hl.ph_zeta == pytest.approx(md.phugoid.zeta, rel=1e-9)
    # Category A: CAP 0.165 is below 0.28, above 0.16 -> Level 2.
    assert handling_from_trim(tr, category="A").sp_frequency == 2


def test_real_pairs():
    # Overdamped short period (-0.5, -4): ω = √2, ζ = 4.5 / (2√2) = 1.59 -> damping Level 2 (A), 1 (B).
    eigs = np.array([-0.005 + 0.05j, -0.005 - 0.05j, -0.5, -4.0])
    wn, zeta, t2 = equivalent_second_order(np.array([-0.5, -4.0]))
    assert wn == pytest.approx(math.sqrt(2.0)) and zeta == pytest.approx(4.5 / (2 * math.sqrt(2.0))) and t2 == INF
    assert handling_from_eigenvalues(eigs, n_alpha=2.0, category="A").sp_damping == 2
    assert handling_from_eigenvalues(eigs, n_alpha=2.0, category="B").sp_damping == 1
    # Static divergence of the short period (roots of opposite signs): worse than Level 3.
    div = handling_from_eigenvalues(np.array([-0.005 + 0.05j, -0.005 - 0.05j, 0.3, -2.0]), n_alpha=10.0)
    assert div.sp_damping == 4 and div.sp_frequency == 4 and div.sp_wn == 0.0
    # Divergent real phugoid: judged by its time to double.
    for sigma, level in ((math.log(2) / 60.0, 3), (math.log(2) / 50.0, 4)):
        ph = handling_from_eigenvalues(np.array([sigma, -0.03, -1 + 1.5j, -1 - 1.5j]), n_alpha=10.0)
        assert ph.phugoid == level and ph.ph_t_double == pytest.approx(math.log(2) / sigma)
    # Stable aperiodic phugoid: ζ >= 1 -> Level 1.
    assert handling_from_eigenvalues(np.array([-0.01, -0.04, -1 + 1.5j, -1 - 1.5j]), n_alpha=10.0).phugoid == 1


def test_grid_equals_batched_trim(seed_grid):
    ds = seed_grid.sel(aircraft=["A320"])
    hl = handling_from_grid(ds, aircraft=fd.get_aircraft("A320"))
    h = ds.altitude.values[:, None, None, None]
    tr = fd.trim("A320", altitude=h, mach=ds.mach.values[None, :, None, None],
                 static_margin=ds.static_margin.values[None, None, :, None],
                 mass_coeff=ds.mass_coeff.values[None, None, None, :])
    ht = handling_from_trim(tr)
    assert np.array_equal(np.asarray(hl.overall)[0], np.asarray(ht.overall))
    assert np.array_equal(np.asarray(hl.sp_frequency)[0], np.asarray(ht.sp_frequency))
    ok = np.isin(np.asarray(tr.status), ("ok", "thrust-limited"))
    np.testing.assert_allclose(np.asarray(hl.cap)[0][ok], np.asarray(ht.cap)[ok], rtol=1e-9)
    assert np.all((np.asarray(hl.overall)[0] == 0) == ~ok)


def test_grid_all_aircraft_and_dataset(seed_grid):
    hl = handling_from_grid(seed_grid, category="C", aircraft=fd.list_aircraft())
    assert hl.overall.shape == seed_grid["status"].shape
    out = handling_dataset(seed_grid, aircraft=fd.list_aircraft())
    assert out["level_overall"].dims == ("category",) + seed_grid["status"].dims
    assert list(out["category"].values) == CATS
    assert np.array_equal(out["level_overall"].sel(category="C").values, hl.overall)
    no_eq = seed_grid["status"].values == "no-equilibrium"
    assert np.all(out["level_overall"].values[:, no_eq] == 0)


def test_masked():
    hl = handling_levels(sp_wn=[1.0, 2.0], sp_zeta=0.5, ph_zeta=0.1, ph_t_double=INF, n_alpha=10.0)
    m = hl.masked(np.array([True, False]))
    assert m.overall.tolist() == [1, 0] and math.isnan(m.cap[1]) and m.assessed.tolist() == [True, False]


@pytest.mark.parametrize(
    "kwargs, text",
    [
        ({"category": "D"}, "'D'"),
        ({"sp_zeta": np.nan}, "NaN"),
        ({"sp_wn": -1.0}, "sp_wn"),
        ({"n_alpha": 0.0}, "n_alpha"),
        ({"sp_wn": [1.0, 2.0, 3.0], "sp_zeta": [0.5, 0.6]}, "broadcast"),
        ({"ph_t_double": "long"}, "ph_t_double"),
    ],
    ids=["category", "nan", "negative-wn", "n-alpha", "shapes", "text"],
)
def test_bad_input(kwargs, text):
    args = dict(GOOD, category="B")
    args.update(kwargs)
    with pytest.raises(InputError, match=text):
        handling_levels(**args)


def test_category_check_and_other_bad_input():
    assert check_category(" c ") == "C"
    with pytest.raises(InputError, match="'A', 'B' or 'C'"):
        check_category("cruise")
    with pytest.raises(InputError, match="n_alpha is required"):
        handling_from_trim(fd.linearize(fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)))
    with pytest.raises(InputError, match="shape"):
        handling_from_eigenvalues([-1.0, -2.0, -3.0], n_alpha=1.0)


def test_charts_are_slide_ready():
    import matplotlib

    matplotlib.use("Agg")
    grid = fd.trim_grid("A320", altitude=[5000, 9000], mach=[0.5, 0.7])
    before = handling_from_grid(grid, aircraft=fd.get_aircraft("A320"))
    after = handling_levels(sp_wn=np.where(before.overall > 0, before.sp_wn, 1.0), sp_zeta=0.7, ph_zeta=0.1,
                            ph_t_double=INF, n_alpha=np.where(before.overall > 0, before.n_alpha, 1.0))
    for chart in (short_period_chart, cap_chart):
        for cat in CATS:
            fig = chart(before, closed_loop=after.masked(before.overall > 0), category=cat)
            ax = fig.axes[0]
            assert "(" in ax.get_xlabel() and "(" in ax.get_ylabel()  # units on both axes
            texts = [t.get_text() for t in ax.get_legend().get_texts()]
            assert any("Level 1" in t and str(SPEC_FREQUENCY[cat][0][0]) in t for t in texts)
            assert any("open loop" in t for t in texts) and any("closed loop" in t for t in texts)
            w, h = fig.get_size_inches()
            assert w / h == pytest.approx(16 / 9)
            buf = io.BytesIO()
            fig.savefig(buf, format="png", dpi=40)
            assert buf.getvalue()[:4] == b"\x89PNG"
    with pytest.raises(InputError, match="HandlingLevels"):
        cap_chart([1, 2, 3])
    assert isinstance(before, HandlingLevels)
