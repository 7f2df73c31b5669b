"""Mode shapes and single-mode runs (issue 28): eigenvectors, their normalisation, participation factors, the
phasors' physics at the report's point, and a mode flown alone on the linear and the non-linear model."""

from __future__ import annotations

import json

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.cli import main
from flightdyn.simulation.period import oscillation_period

POINT = dict(altitude=8000.0, mach=0.7, static_margin=0.2, mass_coeff=1.0)  # the report's session-3 point


@pytest.fixture(scope="module")
def trimmed():
    return fd.trim("A320", **POINT)


@pytest.fixture(scope="module")
def shapes(trimmed):
    return fd.mode_shapes(fd.linearize(trimmed))


def test_each_vector_is_an_eigenvector_of_its_model(trimmed, shapes):
    lin = fd.linearize(trimmed)
    for s in shapes.a4 + shapes.a5:
        a = lin.A4 if s.model == "A4" else lin.A5
        residual = np.abs(a @ s.vector - s.eigenvalue * s.vector).max()
        assert residual <= 1e-12 * np.abs(a).max() * np.abs(s.vector).max(), (s.model, s.mode, residual)


def test_normalisation_theta_one_at_phase_zero_or_largest_component_one(shapes):
    for s in shapes.a4 + shapes.a5:
        if s.mode == "altitude":
            assert not s.oscillatory and np.max(s.magnitude) == pytest.approx(1.0, abs=1e-14)
            assert np.argmax(s.magnitude) == s.states.index("h_G")  # the slow mode is a climb: h_G leads
        else:
            assert s.oscillatory
            theta = s.states.index("theta")
            assert s.vector[theta] == pytest.approx(1.0 + 0.0j, abs=1e-14) and s.phase_deg[theta] == 0.0


def test_participation_factors_sum_to_one_per_state(shapes):
    for own in (shapes.a4, shapes.a5):
        total = sum(s.participation for s in own)
        np.testing.assert_allclose(total, 1.0, atol=1e-10)


def test_phasors_say_what_each_mode_moves(shapes):
    """At the report's point: in the phugoid α hardly moves (|α| = 0.030 of θ in A4, 0.034 in A5) while the
    speed swings a quarter period ahead of θ (phase +96°, |ΔV/V_e| = 0.80 of θ); in the short period α and θ
    move together (|α| = 1.12 θ) at constant speed (|ΔV/V_e| = 0.015 of θ)."""
    ph, sp = shapes.shape("phugoid", "A4"), shapes.shape("short_period", "A4")
    i = {name: ph.states.index(name) for name in ph.states}
    assert ph.magnitude[i["alpha"]] < 0.05 * min(ph.magnitude[i["theta"]], ph.magnitude[i["V_a"]])
    assert 80.0 < ph.phase_deg[i["V_a"]] < 110.0 and 0.7 < ph.magnitude[i["V_a"]] < 0.9
    assert sp.magnitude[i["alpha"]] > 1.0 and sp.magnitude[i["V_a"]] < 0.02
    ph5 = shapes.shape("phugoid", "A5")
    assert ph5.magnitude[ph5.states.index("alpha")] < 0.05


def test_batched_shapes_equal_the_shapes_of_each_point():
    tr = fd.trim("A320", altitude=np.array([4000.0, 8000.0]), mach=0.7, static_margin=0.2, mass_coeff=1.0)
    batch = fd.mode_shapes(fd.linearize(tr))
    for k, h in enumerate((4000.0, 8000.0)):
        one = fd.mode_shapes(fd.linearize(fd.trim("A320", altitude=h, mach=0.7, static_margin=0.2, mass_coeff=1.0)))
        for b, s in zip(batch.a4 + batch.a5, one.a4 + one.a5):
            np.testing.assert_allclose(b.vector[k], s.vector, rtol=1e-9, atol=1e-12)
            np.testing.assert_allclose(b.participation[k], s.participation, atol=1e-9)


@pytest.mark.parametrize("mode", ["phugoid", "short_period"])
def test_a_mode_flown_alone(trimmed, mode):
    """The linear run stays in its mode (the others below 1e-10 of ε) and oscillates at 2π/ω_d; the non-linear
    run leaks into the others by its second-order terms only: the leak relative to ε halves with ε."""
    runs = [fd.excite_mode(trimmed, mode, eps) for eps in (0.02, 0.01, 0.005)]
    shape = runs[0].shape
    for run in runs:
        assert run.leak("linear") < 1e-10
        c = run.modal_linear[mode]
        assert abs(c[0] - run.amplitude / 2) < 1e-12  # Δx(0) = Re(ε v) = (ε v + ε v̄)/2
    theta = runs[1].linear.deviations()["theta"].values
    period = oscillation_period(runs[1].linear.data.time.values, theta).period  # zero crossings of the run
    assert period == pytest.approx(2 * np.pi / shape.eigenvalue.imag, rel=1e-6)
    leaks = np.array([run.leak("nonlinear") * run.amplitude for run in runs])  # absolute leak
    slope = np.polyfit(np.log([0.02, 0.01, 0.005]), np.log(leaks), 1)[0]
    assert 1.9 < slope < 2.1, slope  # ∝ ε²
    assert leaks.min() > 0  # the non-linear model does leave the mode


def test_an_a4_mode_leaks_at_first_order_on_the_non_linear_model(trimmed):
    """A4 drops the density gradient: the non-linear phugoid started in A4's leaves it by an amount ∝ ε."""
    relative = [fd.excite_mode(trimmed, "phugoid", eps, model="A4").leak("nonlinear") for eps in (0.02, 0.005)]
    assert relative[1] > 0.6 * relative[0]  # ∝ ε²: it would be 0.25; ∝ ε: about 1


def test_bad_requests_name_the_value(trimmed):
    with pytest.raises(fd.InputError, match="mode 'dutch_roll'"):
        fd.excite_mode(trimmed, "dutch_roll")
    with pytest.raises(fd.InputError, match=r"amplitude = 0.5"):
        fd.excite_mode(trimmed, "phugoid", 0.5)
    with pytest.raises(fd.InputError, match="altitude"):
        fd.mode_shapes(fd.linearize(trimmed)).shape("altitude", "A4")


def test_cli_modes_shapes_json(capsys):
    assert main(["modes", "--aircraft", "A320", "--altitude", "8000", "--mach", "0.7", "--static-margin", "0.2",
                 "--mass-coeff", "1", "--shapes", "--json"]) == 0
    record = json.loads(capsys.readouterr().out)["shapes"]
    assert set(record) == {"A4", "A5"} and set(record["A5"]) == {"phugoid", "short_period", "altitude"}
    assert record["A4"]["phugoid"]["states"]["theta"]["vector"] == [1.0, 0.0]
    assert main(["modes", "--aircraft", "A320", "--altitude", "8000", "--mach", "0.7", "--static-margin", "0.2",
                 "--mass-coeff", "1", "--shapes"]) == 0
    assert "A4 phugoid: alpha" in capsys.readouterr().out
