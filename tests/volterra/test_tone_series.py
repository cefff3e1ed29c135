"""The order-by-order tone series against (3.10) with the harmonic-probing GFRFs."""

import numpy as np
import pytest

from camless.volterra.spectra import _state_terms
from camless.volterra.tone_series import tone_state_orders


def test_tone_series_equals_3_10_with_the_probing_gfrfs(poly6):
    """Two independent computations of the order-n terms: associated linear equations on the
    tone's samples, and (3.10) with the symmetric GFRFs H_n (harmonic probing)."""
    f = np.array([3.0, 25.0, 29.0, 80.0])
    U = -1j * np.array([0.5, 1.75])  # scaled amplitudes (mm)
    fast = _state_terms(poly6, f, U, 6, "tones")
    ref = _state_terms(poly6, f, U, 6, "probing")
    np.testing.assert_allclose(fast, ref, rtol=0, atol=1e-13 * np.abs(ref).max())


def test_each_order_has_only_its_parity_and_degree(poly6):
    X = tone_state_orders(poly6, [25.0], 6)
    for n in range(1, 7):
        for m in range(7):
            if (n - m) % 2 or m > n:
                assert np.all(X[n - 1, :, m] == 0)
            else:
                assert np.abs(X[n - 1, :, m]).max() > 0, (n, m)


def test_bad_requests(poly6):
    with pytest.raises(ValueError, match="positive"):
        tone_state_orders(poly6, [0.0], 4)
    with pytest.raises(ValueError, match="n_max"):
        tone_state_orders(poly6, [10.0], 0)


def test_two_state_nested_form_equals_the_monomial_recursion(actuator):
    """The fast path for two nonlinear states (Horner form over x_s) against the generic
    monomial recursion, to order 12."""
    from camless.volterra.taylor import polynomial_system

    poly = polynomial_system(actuator, order=12)
    f = np.array([2.0, 29.0, 91.0])
    fast = tone_state_orders(poly, f, 12)
    generic = tone_state_orders(poly, f, 12, _generic=True)
    np.testing.assert_allclose(fast, generic, rtol=0, atol=1e-13 * np.abs(generic).max())
