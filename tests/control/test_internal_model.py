"""Internal-model poles where they must be, continuous and after discretization."""

import numpy as np
import pytest

from camless.control.design_model import zoh
from camless.control.exosystem import Reference, exosystem_matrices
from camless.control.internal_model import InternalModel, nfold_sum_multiples


def test_nfold_sums_of_the_reference_frequencies():
    assert nfold_sum_multiples((1,), 1) == (0, 1)
    assert nfold_sum_multiples((1,), 4) == (0, 1, 2, 3, 4)
    assert nfold_sum_multiples((1, 3), 2) == (0, 1, 2, 3, 4, 6)
    with pytest.raises(ValueError):
        nfold_sum_multiples((1,), 0)


def test_low_order_model_is_the_exosystem():
    w = 2 * np.pi * 10
    A, _ = InternalModel.low_order().continuous(w)
    Ar, _ = exosystem_matrices(w)
    np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(A)),
                               np.sort_complex(np.linalg.eigvals(Ar)), atol=1e-12)


@pytest.mark.parametrize("N", [1, 4, 12])
def test_discrete_poles_exactly_on_the_unit_circle_at_k_omega(N):
    im = InternalModel.high_order(N)
    w, dt = 2 * np.pi * 10.0, 1e-4
    np.testing.assert_allclose(np.sort_complex(im.poles(w)),
                               np.sort_complex(1j * w * np.r_[0, np.arange(1, N + 1),
                                                              -np.arange(1, N + 1)]), atol=1e-9)
    Phi, Gam = im.discrete(w, dt)
    z = np.linalg.eigvals(Phi)
    np.testing.assert_allclose(np.abs(z), 1.0, atol=1e-13)
    ang = np.sort(np.abs(np.angle(z)))
    want = np.sort(np.abs(np.angle(np.exp(im.poles(w) * dt))))
    np.testing.assert_allclose(ang, want, atol=1e-13)


def test_blockwise_zoh_equals_matrix_exponential():
    im = InternalModel.high_order(5)
    w, dt = 2 * np.pi * 17.0, 1e-4
    A, B = im.continuous(w)
    Phi, Gam = im.discrete(w, dt)
    Pe, Ge = zoh(A, B, dt)
    np.testing.assert_allclose(Phi, Pe, atol=1e-12)
    np.testing.assert_allclose(Gam, Ge, atol=1e-12)


def test_characteristic_polynomial_would_move_the_poles():
    """Why rotation blocks: the polynomial of the N = 12 model at 10 kHz loses its roots."""
    im = InternalModel.high_order(12)
    Phi, _ = im.discrete(2 * np.pi * 10.0, 1e-4)
    roots = np.roots(np.poly(Phi))
    blocks = np.linalg.eigvals(Phi)
    assert np.max(np.abs(np.abs(blocks) - 1)) < 1e-13
    assert np.max(np.abs(np.abs(roots) - 1)) > 1e-6


def test_reference_phase_and_value():
    ref = Reference(2e-3, 1e-3, 5.0, 1.0, 15.0, -np.pi / 2)
    t = np.array([0.0, 15.0])
    np.testing.assert_allclose(ref.frequency_hz(t), [5.0, 20.0])
    np.testing.assert_allclose(ref.theta(15.0), 2 * np.pi * (5 * 15 + 0.5 * 225))
    np.testing.assert_allclose(ref.value(0.0), 2e-3, atol=1e-15)
    with pytest.raises(ValueError):
        Reference(2e-3, 1e-3, 5.0, -1.0, 15.0)
