"""Modal form, stability and controllability (seed session 3, Q4) on hand-made systems and the six aircraft."""

from __future__ import annotations

import math

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.core.errors import InputError
from flightdyn.analysis.stability import analyze_stability, controllability, modal_form, stability

from conftest import AIRCRAFT_NAMES


def rot(sigma, omega):
    return np.array([[sigma, omega], [-omega, sigma]])


def block_diag(*blocks):
    n = sum(np.atleast_2d(b).shape[0] for b in blocks)
    out = np.zeros((n, n))
    k = 0
    for b in blocks:
        b = np.atleast_2d(b)
        out[k:k + b.shape[0], k:k + b.shape[0]] = b
        k += b.shape[0]
    return out


def chosen(name):
    return fd.linearize(fd.trim(name, altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5))


def assert_block_diagonal(mf):
    mask = np.zeros_like(mf.A_modal, dtype=bool)
    for k in range(len(mf.block_sizes)):
        s = mf.block_slice(k)
        mask[s, s] = True
        lam = mf.block_eigenvalues[k]
        expected = rot(lam.real, lam.imag) if mf.block_sizes[k] == 2 else np.array([[lam.real]])
        assert np.array_equal(mf.A_modal[s, s], expected)
    assert np.all(mf.A_modal[~mask] == 0.0)


@pytest.mark.parametrize("name", AIRCRAFT_NAMES, ids=AIRCRAFT_NAMES)
def test_modal_form_reproduces_a4(name):
    lin = chosen(name)
    a, b = lin.A4, lin.B4
    mf = modal_form(a, b)
    assert np.max(np.abs(mf.T @ mf.A_modal @ mf.T_inv - a)) < 1e-10
    assert np.max(np.abs(mf.T_inv @ a @ mf.T - mf.A_modal)) < 1e-10
    np.testing.assert_allclose(mf.T @ mf.B_modal, b, atol=1e-10)
    assert_block_diagonal(mf)
    assert mf.block_sizes == (2, 2) and mf.block_names == ("phugoid", "short period")
    # Eigenvalues of the blocks are those of A4 (numpy, independently).
    np.testing.assert_allclose(np.sort_complex(mf.eigenvalues), np.sort_complex(np.linalg.eigvals(a)), atol=1e-12)
    md = fd.modes(lin)
    assert mf.block_eigenvalues[1] == pytest.approx(md.short_period.eigenvalue, rel=1e-9)


def test_modal_form_hand_made():
    a0 = block_diag(rot(-1.0, 2.0), -3.0, -0.5)
    rng = np.random.default_rng(1)
    p = rng.normal(size=(4, 4))
    a = p @ a0 @ np.linalg.inv(p)
    mf = modal_form(a)
    assert mf.block_sizes == (1, 2, 1)  # |λ| = 0.5, √5, 3
    assert mf.block_names == ("phugoid (real)", "short period", "short period (real)")
    np.testing.assert_allclose(mf.block_eigenvalues, [-0.5, -1 + 2j, -3.0], atol=1e-12)
    assert mf.residual < 1e-12 and mf.B_modal.shape == (4, 0)
    assert_block_diagonal(mf)
    # Another size: names are generic.
    mf3 = modal_form(block_diag(rot(-0.2, 1.0), -2.0), [1.0, 0.0, 1.0])
    assert mf3.block_names == ("mode 1", "mode 2") and mf3.B_modal.shape == (3, 1)


def test_modal_form_refuses_defective_and_bad_input():
    with pytest.raises(InputError, match="not diagonalisable"):
        modal_form(np.array([[-1.0, 1.0], [0.0, -1.0]]))
    with pytest.raises(InputError, match="square"):
        modal_form(np.zeros((2, 3)))
    with pytest.raises(InputError, match="NaN"):
        modal_form(np.full((2, 2), np.nan))
    with pytest.raises(InputError, match="rows"):
        modal_form(np.eye(3), np.ones((2, 1)))


def test_kalman_rank_three_by_construction():
    # The real mode -0.5 gets no input: rank 3, and exactly that mode fails PBH.
    a = block_diag(rot(-1.0, 2.0), -3.0, -0.5)
    b = np.array([1.0, 0.0, 1.0, 0.0])
    c = controllability(a, b)
    assert c.rank == 3 and not c.controllable
    assert c.matrix.shape == (4, 4)
    np.testing.assert_allclose(c.matrix[:, 1], a @ b)
    assert c.pbh_controllable.tolist() == [False, True, True]  # blocks: -0.5, -1±2i, -3
    assert c.uncontrollable_modes == ("phugoid (real)",)
    assert c.pbh_margin[0] < 1e-15 and c.modal_input_gain[0, 0] < 1e-15
    # A second input on that state makes the pair controllable.
    both = controllability(a, np.column_stack([b, [0.0, 0.0, 0.0, 1.0]]))
    assert both.rank == 4 and both.controllable and both.pbh_controllable.all()


def test_kalman_rank_companion_and_repeated_modes():
    # Controllable canonical form: rank 4 whatever the coefficients.
    a = np.array([[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [-2.0, -5.0, -6.0, -3.0]])
    assert controllability(a, [0, 0, 0, 1.0]).rank == 4
    # Two identical decoupled second-order modes driven by one input: rank 2.
    a2 = block_diag(rot(-0.3, 1.0), rot(-0.3, 1.0))
    c = controllability(a2, [1.0, 0.0, 1.0, 0.0])
    assert c.rank == 2 and not c.pbh_controllable.any()


@pytest.mark.parametrize("name", AIRCRAFT_NAMES, ids=AIRCRAFT_NAMES)
def test_aircraft_controllable_from_phr_and_pbh_agrees(name):
    q4 = analyze_stability(chosen(name))
    assert q4.phr.rank == 4 and q4.both.rank == 4
    assert q4.phr.pbh_controllable.all() and q4.both.pbh_controllable.all()
    assert q4.pbh_agrees_with_kalman
    assert q4.phr.inputs == ("dphr",) and q4.both.inputs == ("dphr", "dth")
    assert np.all(q4.phr.modal_input_gain > 0)
    assert q4.stability.stable


def test_a320_controllability_numbers():
    lin = chosen("A320")
    q4 = analyze_stability(lin)
    # Independent Kalman matrix from δ_PHR alone.
    a, b = lin.A4, lin.B4[:, :1]
    kalman = np.hstack([b, a @ b, a @ a @ b, a @ a @ a @ b])
    np.testing.assert_allclose(q4.phr.matrix, kalman, rtol=1e-12, atol=1e-15)
    assert np.linalg.matrix_rank(kalman) == 4
    s = np.linalg.svd(kalman, compute_uv=False)
    assert s[-1] / s[0] > 1e-3  # far from rank-deficient


def test_pbh_agrees_with_kalman_on_random_systems():
    rng = np.random.default_rng(7)
    for _ in range(20):
        a = rng.normal(size=(4, 4))
        b = rng.normal(size=(4, 1))
        if rng.random() < 0.5:  # make one mode uncontrollable: b in an invariant subspace
            w, v = np.linalg.eig(a)
            if np.all(np.abs(w.imag) < 1e-12):
                b = v[:, :3].real @ rng.normal(size=(3, 1))
        c = controllability(a, b)
        assert c.controllable == bool(c.pbh_controllable.all())


def test_stability_batched_and_margins():
    stable = block_diag(rot(-0.01, 0.05), rot(-1.0, 1.5))
    unstable = block_diag(rot(0.02, 0.05), rot(-1.0, 1.5))
    st = stability(np.stack([stable, unstable]))
    assert st.stable.tolist() == [True, False]
    assert st.margin[0] == pytest.approx(0.01) and st.slowest_t_half[0] == pytest.approx(math.log(2) / 0.01)
    assert st.fastest_t_double[1] == pytest.approx(math.log(2) / 0.02) and math.isnan(st.slowest_t_half[1])
    assert st.min_damping[0] == pytest.approx(0.01 / math.hypot(0.01, 0.05))
    one = stability(stable)
    assert one.stable.shape == () and bool(one.stable) is True and one.eigenvalues[0].real == pytest.approx(-0.01)


def test_analyze_stability_refuses_batches():
    lin = fd.linearize(fd.trim("A320", altitude=[7000, 8000], mach=0.7, static_margin=0.2, mass_coeff=0.5))
    with pytest.raises(InputError, match="single point"):
        analyze_stability(lin)
    with pytest.raises(InputError, match="LinearModel"):
        analyze_stability(np.eye(4))
    with pytest.raises(InputError, match="rtol"):
        controllability(np.eye(2), [1.0, 0.0], rtol=2.0)


def test_kalman_matrix_is_python_controls_ctrb():
    """The Kalman matrix written with numpy equals python-control's ``ctrb`` (an independent implementation)."""
    import control

    from flightdyn.analysis.stability import kalman_matrix

    rng = np.random.default_rng(7)
    for n, m in ((4, 1), (5, 2), (3, 3)):
        a, b = rng.normal(size=(n, n)), rng.normal(size=(n, m))
        np.testing.assert_allclose(kalman_matrix(a, b), np.asarray(control.ctrb(a, b)), rtol=1e-13, atol=1e-13)
