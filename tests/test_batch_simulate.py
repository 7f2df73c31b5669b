"""Batched non-linear simulation (issue 5, item 4) against independent truth.

- the compiled right-hand side (``flightdyn.model.equations.derivative`` through numba) =
  ``flightdyn.model.dynamics.state_derivative`` (the same source on arrays, rounding only);
- the batched RK4 = ``solve_ivp(DOP853, rtol=1e-10)`` (via ``flightdyn.simulation.trajectory``) within 1e-6 of
  the response amplitude at the automatic step, on the wind shear of the six aircraft at
  different conditions, open and closed loop, and with input signals;
- the peaks = the dense reference solution sampled every 0.5 ms;
- runs that leave the domain are flagged at the time ``simulate``'s event finds, frozen, and
  leave the other runs as they would be without them;
- batched Ackermann = ``control.place``; the batched design = ``design_phr_feedback``.
"""

from __future__ import annotations

import dataclasses

import control
import numpy as np
import pytest
import xarray as xr

import flightdyn as fd
from flightdyn.qualities.feedback_batch import acker_batch, design_phr_feedback_batch
from flightdyn.simulation.batch import EXIT_REASONS, STEP_MAX, STEP_RULE, STEPS_PER_SECOND, choose_step, simulate_batch
from flightdyn.simulation import rk4
from flightdyn.simulation.trims import concat_trims, select_trims
from flightdyn.core.constants import G0
from flightdyn.qualities.control_design import DesignError, design_phr_feedback
from flightdyn.model.dynamics import IDX4, STATE_NAMES, forces, state_derivative
from flightdyn.core.errors import InputError
from flightdyn.simulation.trajectory import ALPHA_MIN, simulate, wind_shear_deviation

from conftest import AIRCRAFT_NAMES

#: One flight condition per aircraft: (altitude m, Mach, m_s, k_m); B737-300 is thrust-limited.
CASES = {
    "A320": (8000.0, 0.7, 0.2, 0.5),
    "B737-800": (6000.0, 0.6, 0.5, 0.2),
    "A319": (3000.0, 0.4, 0.3, 0.8),
    "A321": (10500.0, 0.75, 0.1, 0.1),
    "B737-700": (9000.0, 0.78, 0.25, 0.9),
    "B737-300": (1000.0, 0.8, 0.5, 1.0),
}
DURATION = 240.0
#: Goal of issue 5: 1e-6 relative or better at the chosen step.
TOLERANCE = 1e-6


def single(name):
    h, mach, ms, km = CASES[name]
    return fd.trim(name, altitude=h, mach=mach, static_margin=ms, mass_coeff=km)


@pytest.fixture(scope="module")
def fleet():
    return [single(name) for name in AIRCRAFT_NAMES]


@pytest.fixture(scope="module")
def batch(fleet):
    return concat_trims(*fleet)


@pytest.fixture(scope="module")
def gains(batch):
    design = design_phr_feedback_batch(batch)
    assert design.designed.all()
    return design.K


@pytest.fixture(scope="module", params=["open loop", "feedback"])
def flown(request, batch, gains):
    """The six wind shears flown together, 1 sample every 0.25 s."""
    k = None if request.param == "open loop" else gains
    dt = choose_step(batch, feedback=k)
    res = simulate_batch(batch, duration=DURATION, initial_deviation=wind_shear_deviation(batch), feedback=k,
                         store_every=int(round(0.25 / dt)))
    return request.param, k, res


@pytest.fixture(scope="module")
def references(flown, fleet):
    """solve_ivp(DOP853, rtol=1e-10) of each run at the batch's samples, with its dense solution."""
    _, k, res = flown
    return [simulate(tr, duration=DURATION, t_eval=res.data["time"].values, initial_deviation=wind_shear_deviation(tr),
                     rtol=1e-10, feedback=None if k is None else k[i]) for i, tr in enumerate(fleet)]


def response_error(states, ref) -> np.ndarray:
    """Per state: max_t |x − x_ref| / max_t |x_ref − x_e(t)| (the error over the response)."""
    amplitude = np.abs(ref.states - ref.reference()).max(axis=0)
    return np.abs(states - ref.states).max(axis=0) / amplitude


def batch_states(res, i):
    return np.stack([res.data[name].values[i] for name in STATE_NAMES], axis=-1)


# --------------------------------------------------------------------------------------------
# The compiled right-hand side


@pytest.mark.parametrize("name", AIRCRAFT_NAMES)
def test_compiled_derivative_equals_state_derivative(name):
    rng = np.random.default_rng(7)
    n = 400
    ac = fd.get_aircraft(name)
    cfg = fd.configure(ac, static_margin=rng.uniform(-0.2, 1.0, n), mass_coeff=rng.uniform(0.1, 1.0, n))
    x = np.column_stack([rng.uniform(0, 1e5, n), rng.uniform(0, 11000, n), rng.uniform(30, 320, n),
                         rng.uniform(-0.5, 1.0, n), rng.uniform(-1.5, 1.5, n), rng.uniform(-0.5, 0.5, n)])
    u = np.column_stack([rng.uniform(-0.3, 0.3, n), rng.uniform(0, 1.2, n)])
    expected = state_derivative(x, u, cfg)
    ptab = rk4.Integrator(cfg, x, u, None, None, 0.1, n).ptab
    out = np.empty((n, 6))
    nz = np.array([rk4._rhs_nz(ptab[i], x[i], u[i, 0], u[i, 1], out[i]) for i in range(n)])
    scale = np.abs(expected).max(axis=0)
    np.testing.assert_allclose(out, expected, rtol=1e-12, atol=1e-13 * scale.max())
    f = forces(x, u, cfg)
    np.testing.assert_allclose(nz, (f.lift + f.thrust * np.sin(x[:, 3])) / (cfg.mass * G0), rtol=1e-12, atol=1e-14)


# --------------------------------------------------------------------------------------------
# Batched = solve_ivp


def test_batched_wind_shear_equals_solve_ivp(flown, references):
    mode, k, res = flown
    worst = 0.0
    for i, ref in enumerate(references):
        assert ref.success
        err = response_error(batch_states(res, i), ref)
        assert err.max() < TOLERANCE, (AIRCRAFT_NAMES[i], mode, err)
        # The controls and the load factor of the samples agree too, to 1e-6 of their excursion.
        for name in ("dphr", "n_z"):
            values = ref[name].values
            span = max(values.max() - values.min(), 1e-300)
            assert np.abs(res.data[name].values[i] - values).max() <= TOLERANCE * span, name
        worst = max(worst, err.max())
    assert res.success and not res.left_domain.any()
    assert worst > 1e-12  # a real comparison, not the same numbers twice


def test_peaks_equal_the_dense_reference(flown, fleet, references):
    mode, k, res = flown
    fine = np.linspace(0.0, DURATION, 480_001)
    for i, tr in enumerate(fleet):
        gain = None if k is None else k[i]
        x = references[i].solution(fine).T
        u = np.broadcast_to(tr.control, (fine.size, 2)).copy()
        if gain is not None:
            u[:, 0] -= (x[:, list(IDX4)] - tr.state[list(IDX4)]) @ gain
        f = forces(x, u, tr.configuration)
        nz = (f.lift + f.thrust * np.sin(x[:, 3])) / (tr.mass * G0)
        run = res.data.isel(run=i)
        span = nz.max() - nz.min()
        assert run["peak_alpha_excursion"].item() == pytest.approx(np.abs(x[:, 3] - tr.alpha).max(), rel=1e-6)
        assert abs(run["peak_load_factor"].item() - nz.max()) < 1e-6 * span
        assert abs(run["min_load_factor"].item() - nz.min()) < 1e-6 * span
        dphr_peak = np.abs(u[:, 0] - tr.dphr).max()
        if gain is None:
            assert run["peak_dphr_excursion"].item() == 0.0
        else:
            assert run["peak_dphr_excursion"].item() == pytest.approx(dphr_peak, rel=1e-6)


def test_input_signals_and_configuration_errors_equal_solve_ivp():
    """Different inputs per run (absolute controls), and a mass error on one run, against simulate."""
    tr = fd.trim("A320", altitude=[5000.0, 9000.0, 2000.0], mach=[0.6, 0.78, 0.45], static_margin=0.25,
                 mass_coeff=[0.3, 0.9, 0.6])
    u_e = np.asarray(tr.control)
    amp = np.array([[0.002, 0.0], [0.0, 0.05], [-0.001, 0.02]])

    def signal(t):  # (3, 2): a PHR sine, a throttle ramp, both
        return u_e + amp * np.array([np.sin(0.7 * t), 1.0 - np.cos(0.2 * t)])

    flown_cfg = fd.configure(fd.get_aircraft("A320"), static_margin=0.25, mass_coeff=[0.3, 0.95, 0.6])
    res = simulate_batch(tr, duration=120.0, input=signal, configuration=flown_cfg, store_every=10)
    times = res.data["time"].values
    for i in range(3):
        # simulate() flies the trim's own configuration: give it the heavier one of run 1.
        ref = simulate(dataclasses.replace(select_trims(tr, i), configuration=flown_cfg[i]), duration=120.0,
                       t_eval=times, rtol=1e-10, input=lambda t, i=i: signal(t)[i])
        scale = np.abs(ref.states - ref.states[0]).max(axis=0)
        err = np.abs(batch_states(res, i) - ref.states).max(axis=0) / scale
        assert err[1:].max() < TOLERANCE, (i, err)
        np.testing.assert_array_equal(res.data["dth"].values[i], [signal(t)[i, 1] for t in times])
    assert res.data["peak_dphr_excursion"].values[0] == pytest.approx(0.002, rel=1e-6)
    assert res.data["mass"].values[1] == pytest.approx(float(np.asarray(flown_cfg.mass)[1]))


# --------------------------------------------------------------------------------------------
# Leaving the domain


def test_a_run_that_leaves_the_domain_is_flagged_and_disturbs_no_other():
    tr = fd.trim("A320", altitude=[3000.0, 150.0, 10900.0, 3000.0], mach=0.5, static_margin=0.2, mass_coeff=0.5)
    dx = np.zeros((4, 6))
    dx[:, 3] = 0.01
    dx[1, 4] = -0.5  # a steep dive from 150 m: below the ISA model's floor, -500 m (SPEC decision 18)
    dx[2, 4] = 0.12  # a zoom from 10 900 m: leaves the troposphere model
    res = simulate_batch(tr, duration=60.0, dt=0.01, initial_deviation=dx, store_every=10)
    d = res.data
    assert d["exit_reason"].values.tolist() == ["none", "altitude", "altitude", "none"]
    assert d["left_domain"].values.tolist() == [False, True, True, False]
    assert np.isnan(d["exit_time"].values[[0, 3]]).all()
    for i in (1, 2):
        ref = simulate(select_trims(tr, i), duration=60.0, dt=0.1, initial_deviation=dx[i], rtol=1e-10)
        assert ref.event == "altitude"
        assert d["exit_time"].values[i] == pytest.approx(ref.event_time, abs=1e-6)
        # Frozen at the exit state: the altitude limit, held to the end.
        h = d["h_G"].values[i]
        after = d["time"].values > d["exit_time"].values[i]
        assert np.all(h[after] == h[-1]) and abs(h[-1] - (-500.0 if i == 1 else 11000.0)) < 2e-3
        assert np.isfinite(d["V_a"].values[i]).all()
    # The other runs: the same as without the failing ones.
    alone = simulate_batch(select_trims(tr, [0, 3]), duration=60.0, dt=0.01, initial_deviation=dx[[0, 3]],
                           store_every=10)
    for name in ("alpha", "V_a", "h_G", "n_z", "peak_load_factor", "min_load_factor", "peak_alpha_excursion"):
        np.testing.assert_allclose(d[name].values[[0, 3]], alone.data[name].values, rtol=1e-13, atol=1e-12)
    masked = res.masked()
    assert np.isnan(masked["alpha"].values[1, -1]) and np.isfinite(masked["alpha"].values[0]).all()
    assert "2 altitude" in res.message


def test_alpha_exit_and_non_finite_input_and_start_outside():
    tr = fd.trim("A320", altitude=5000.0, mach=0.6, static_margin=0.2, mass_coeff=0.5)
    u_e = np.asarray(tr.control)

    def signal(t):
        u = np.tile(u_e, (4, 1))
        u[1, 0] += 0.4 * min(t, 1.0)  # a PHR runaway nose down: alpha below -30 deg
        u[2, 1] = np.nan if t > 2.0 else u_e[1]  # the throttle signal fails
        return u

    dx = np.zeros((4, 6))
    dx[3, 3] = ALPHA_MIN - tr.alpha - 0.01  # starts outside the domain
    res = simulate_batch(tr, duration=20.0, dt=0.01, initial_deviation=dx, input=signal, store_every=10)
    d = res.data
    assert d["exit_reason"].values.tolist() == ["none", "alpha", "non-finite", "alpha"]
    assert d["exit_time"].values[3] == 0.0 and 2.0 <= d["exit_time"].values[2] <= 2.01
    assert d["alpha"].values[1, -1] == pytest.approx(ALPHA_MIN, abs=1e-6)
    assert np.isfinite(d["alpha"].values[[0, 1, 3]]).all() and np.isfinite(d["V_a"].values[2]).all()
    # The run that kept its controls is the trim, held.
    assert np.abs(d["alpha"].values[0] - tr.alpha).max() < 1e-9


# --------------------------------------------------------------------------------------------
# Storage, summaries, layout


def test_summaries_do_not_depend_on_what_is_stored(batch):
    dx = wind_shear_deviation(batch)
    every = simulate_batch(batch, duration=30.0, dt=0.02, initial_deviation=dx)
    sparse = simulate_batch(batch, duration=30.0, dt=0.02, initial_deviation=dx, store_every=7)
    none = simulate_batch(batch, duration=30.0, dt=0.02, initial_deviation=dx, trajectories=False)
    assert every.data.sizes["time"] == 1501 and sparse.data.sizes["time"] == 216 and "time" not in none.data.dims
    assert sparse.data["time"].values[-1] == 30.0
    np.testing.assert_array_equal(sparse.data["alpha"].values[:, :-1], every.data["alpha"].values[:, ::7])
    for name in ("peak_alpha_excursion", "peak_load_factor", "min_load_factor", "peak_dphr_excursion"):
        np.testing.assert_array_equal(every.data[name].values, none.data[name].values)
        np.testing.assert_array_equal(sparse.data[name].values, none.data[name].values)
    xr.testing.assert_identical(every.summary().drop_attrs(), none.summary().drop_attrs())


def test_dataset_layout_units_and_names(flown):
    _, _, res = flown
    d = res.data
    assert d["alpha"].dims == ("run", "time") and d["peak_load_factor"].dims == ("run",)
    for name, var in d.variables.items():
        if name not in ("run", "gain"):
            assert "units" in var.attrs, name
        assert "long_name" in var.attrs, name
    assert set(d["exit_reason"].values) <= set(EXIT_REASONS)
    assert d.attrs["dt"] == res.dt and d.attrs["n_steps"] * res.dt == pytest.approx(DURATION)
    np.testing.assert_allclose(d["gamma"], d["theta"] - d["alpha"])
    assert d["trim_status"].values.tolist()[-1] == "thrust-limited"


def test_automatic_step_follows_its_rule(batch, gains):
    for k in (None, gains):
        lin = fd.linearize(batch)
        a4 = lin.A4 if k is None else lin.A4 - lin.B4[..., :1] * k[:, None, :]
        fastest = np.abs(np.linalg.eigvals(a4)).max()
        dt = choose_step(batch, feedback=k)
        per_second = round(1.0 / dt)
        assert dt <= min(STEP_MAX, STEP_RULE / fastest) and per_second in STEPS_PER_SECOND
        position = STEPS_PER_SECOND.index(per_second)
        assert position == 0 or 1.0 / STEPS_PER_SECOND[position - 1] > STEP_RULE / fastest
    assert choose_step(single("A320")) == pytest.approx(0.04)


def test_memory_guard_and_bad_input(batch):
    tr = single("A320")
    with pytest.raises(InputError, match="store_every >="):
        simulate_batch(tr, duration=3600.0, dt=1e-3, initial_deviation=np.zeros((200, 6)))
    none = fd.trim("A320", altitude=11000, mach=[0.3, 0.7], static_margin=0.2, mass_coeff=1.0)
    with pytest.raises(InputError, match="no-equilibrium.*select_trims"):
        simulate_batch(none, duration=10.0)
    bad = [
        dict(duration=0.0), dict(duration=1e5), dict(duration=10.0, dt=-1.0), dict(duration=10.0, dt=20.0),
        dict(duration=10.0, store_every=0), dict(duration=10.0, store_every=1.5), dict(duration=10.0, trajectories=1),
        dict(duration=10.0, initial_deviation=np.zeros(5)), dict(duration=10.0, initial_deviation=np.zeros((4, 6))),
        dict(duration=10.0, feedback=[1.0, 2.0]), dict(duration=10.0, feedback=[np.nan, 0, 0, 0]),
        dict(duration=10.0, input="up"), dict(duration=10.0, input=lambda t: np.zeros(3)),
        dict(duration=10.0, input=lambda t: np.full(2, np.nan)), dict(duration=10.0, configuration="heavy"),
    ]
    for kwargs in bad:
        with pytest.raises(InputError):
            simulate_batch(batch, **kwargs)
    with pytest.raises(InputError):
        simulate_batch("A320", duration=10.0)
    with pytest.raises(TypeError):
        simulate_batch(batch, duration=10.0, rtol=1e-6)
    with pytest.raises(TypeError):
        simulate_batch(batch, 10.0)


def test_select_and_concat_trims(batch, fleet):
    assert batch.state.shape == (6, 6) and batch.aircraft is None
    np.testing.assert_array_equal(batch.state[2], fleet[2].state)
    two = select_trims(batch, [4, 1])
    assert two.status.tolist() == [fleet[4].status, fleet[1].status]
    assert float(two.configuration.mass[1]) == fleet[1].mass
    mask = select_trims(batch, np.asarray(batch.status) == "ok")
    assert mask.state.shape == (5, 6)
    grid = fd.trim("A320", altitude=[3000.0, 6000.0], mach=[[0.4], [0.6]], static_margin=0.2, mass_coeff=0.5)
    flat = concat_trims(grid)
    assert flat.state.shape == (4, 6) and flat.aircraft.name == "A320"
    with pytest.raises(InputError):
        simulate_batch(grid, duration=1.0)
    with pytest.raises(InputError):
        select_trims(fleet[0], [0])
    one = select_trims(batch, 0)
    assert one.status == "ok" and one.state.shape == (6,) and isinstance(one.alpha, float)


# --------------------------------------------------------------------------------------------
# Batched pole placement


def test_acker_batch_equals_control_place():
    rng = np.random.default_rng(3)
    tr = fd.trim("A321", altitude=rng.uniform(1000, 10000, 40), mach=rng.uniform(0.45, 0.8, 40),
                 static_margin=rng.uniform(0.1, 0.6, 40), mass_coeff=rng.uniform(0.1, 1.0, 40))
    tr = select_trims(tr, tr.success)
    lin = fd.linearize(tr)
    a4, b = lin.A4, lin.B4[..., :1]
    wn = rng.uniform(1.0, 3.0, a4.shape[0])
    poles = np.stack([-0.3 * wn + 1j * 0.9 * wn, -0.3 * wn - 1j * 0.9 * wn,
                      np.full(wn.shape, -0.02 + 0.06j), np.full(wn.shape, -0.02 - 0.06j)], axis=-1)
    k = acker_batch(a4, b, poles)
    for i in range(a4.shape[0]):
        expected = np.asarray(control.place(a4[i], b[i], poles[i])).ravel()
        np.testing.assert_allclose(k[i], expected, rtol=1e-7, atol=1e-9 * np.abs(expected).max())
        closed = np.sort_complex(np.linalg.eigvals(a4[i] - b[i] @ k[i][None, :]))
        np.testing.assert_allclose(closed, np.sort_complex(poles[i]), rtol=1e-8, atol=1e-10)
    # Generic matrices of other sizes, and an uncontrollable pair.
    a3 = rng.normal(size=(5, 3, 3))
    b3 = rng.normal(size=(5, 3))
    p3 = np.array([-1.0, -2.0 + 1j, -2.0 - 1j])
    k3 = acker_batch(a3, b3, p3)
    for i in range(5):
        np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(a3[i] - np.outer(b3[i], k3[i]))),
                                   np.sort_complex(p3), atol=1e-8)
    assert np.isnan(acker_batch(np.diag([1.0, 2.0]), np.array([1.0, 0.0]), [-1.0, -2.0])).all()
    with pytest.raises(InputError, match="conjugation"):
        acker_batch(a3[0], b3[0], [-1.0, -2.0 + 1j, -2.0 + 1j])
    with pytest.raises(InputError):
        acker_batch(a3[0], b3[0], [-1.0, -2.0])


@pytest.mark.parametrize("category", ["A", "B", "C"])
def test_batched_design_equals_design_phr_feedback(category):
    rng = np.random.default_rng(11)
    names = rng.choice(AIRCRAFT_NAMES, 24)
    trims = [fd.trim(str(nm), altitude=float(h), mach=float(m), static_margin=float(s), mass_coeff=float(k))
             for nm, h, m, s, k in zip(names, rng.uniform(0, 11000, 24), rng.uniform(0.35, 0.85, 24),
                                       rng.uniform(0.05, 1.0, 24), rng.uniform(0.1, 1.0, 24))]
    tr = concat_trims(*trims)
    d = design_phr_feedback_batch(tr, category=category)
    failures = 0
    for i, one in enumerate(trims):
        if not one.success:
            assert not d.designed[i] and d.reason[i] == "no equilibrium"
            continue
        try:
            ref = design_phr_feedback(one, category=category)
        except DesignError:
            failures += 1
            assert not d.designed[i] and d.reason[i]
            continue
        assert d.designed[i], d.reason[i]
        np.testing.assert_allclose(d.target_poles[i], ref.target_poles, rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(d.K[i], ref.K, rtol=1e-7, atol=1e-8 * np.abs(ref.K).max())
        assert d.placement_error[i] < 1e-8
    assert d.n_designed + failures + int((~np.asarray(tr.success)).sum()) == len(trims)
