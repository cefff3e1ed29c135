"""SK iteration on T(jw) (3.74)-(3.75): stopping rule, pole/zero assignment and its errors, the
Gauss-Newton polish against SK's noise bias, and the phase least-squares peer (3.66)."""

import numpy as np
import pytest
from ident_systems import harmonic_set, true_block, true_model

from camless.identification.linear_block import (
    LinearBlock,
    PhaseSplitError,
    fit_linear_block,
    sk_allpass,
    split_allpass,
    wrapped_phase_error,
)
from camless.identification.peer import phase_least_squares

W = 2 * np.pi * np.linspace(1.0, 100.0, 100)


def test_allpass_of_a_known_block_is_recovered_and_split():
    blk = true_block()
    phi = np.angle(blk(1j * W))
    res = sk_allpass(W, np.exp(2j * phi), 4)
    assert res.converged and res.iterations < 20 and res.cost < 1e-25
    got = split_allpass(res.roots)
    np.testing.assert_allclose(np.sort_complex(got.poles), np.sort_complex(blk.poles), rtol=1e-9)
    np.testing.assert_allclose(got.zeros, blk.zeros, rtol=1e-9)
    # a phase off by pi (a negative real bracket in (3.63)) gives the same T and the same G
    got2, _ = fit_linear_block(W, phi + np.pi, 4)
    np.testing.assert_allclose(np.sort_complex(got2.poles), np.sort_complex(blk.poles),
                               rtol=1e-9)
    assert np.max(np.abs(wrapped_phase_error(got2, W, phi))) < 1e-9


def test_stopping_rule_reports_non_convergence():
    blk = true_block()
    T = np.exp(2j * np.angle(blk(1j * W)))
    res = sk_allpass(W, T, 4, max_iter=1)
    assert not res.converged and res.iterations == 1
    with pytest.raises(PhaseSplitError, match="did not converge"):
        fit_linear_block(W, np.angle(blk(1j * W)), 4, max_iter=1)


def test_unassignable_roots_raise():
    with pytest.raises(PhaseSplitError, match="imaginary axis"):
        split_allpass(np.array([-10.0, 5j, -5j]))
    with pytest.raises(PhaseSplitError, match="not be causal"):
        split_allpass(np.array([-10.0, 3.0, 4.0]))
    # a pure phase lead (the phase of s + 10) needs a zero and no pole: no causal G
    with pytest.raises(PhaseSplitError, match="not be causal"):
        fit_linear_block(W, np.angle(1j * W + 10.0), 1)
    # phase is known modulo pi only: a right-half-plane zero's phase is that of a stable pole,
    # and the fit returns the stable, minimum-phase block with that phase (the thesis's
    # assumption), never a non-minimum-phase one
    blk = LinearBlock(poles=np.array([-200.0 + 0j]), zeros=np.array([300.0 + 0j]))
    got, _ = fit_linear_block(W, np.angle(blk(1j * W)), 2)
    assert got.m == 0 and np.all(got.poles.real < 0)
    np.testing.assert_allclose(np.sort(got.poles.real), [-300.0, -200.0], rtol=1e-9)


def test_polish_removes_sk_noise_bias_and_matches_the_peer_where_it_converges():
    truth = true_model("wiener")
    hs = harmonic_set(truth, 1e-2, seed=0)
    w, phi = hs.omega, hs.phase
    sk, r_sk = fit_linear_block(w, phi, 4)
    pol, r_pol = fit_linear_block(w, phi, 4, polish=True)
    assert r_pol.cost < r_sk.cost
    ls, sol = phase_least_squares(w, phi, 3, 1)     # converges from the generic start here
    assert sol.success
    np.testing.assert_allclose(np.sort_complex(pol.poles), np.sort_complex(ls.poles),
                               rtol=1e-5)

    def err(b):
        return np.max(np.abs(np.sort_complex(b.poles) - np.sort_complex(truth.block.poles))
                      / np.abs(np.sort_complex(truth.block.poles)))
    assert err(pol) < 0.5 * err(sk)
