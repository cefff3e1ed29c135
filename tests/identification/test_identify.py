"""Recovery of known Wiener and Hammerstein systems (3.48)-(3.78): exact without noise, error
growing smoothly with noise, and the wrong structure fitting clearly worse."""

import numpy as np
import pytest
from ident_systems import F_HZ, harmonic_set, true_block, true_model

from camless.identification.block_models import STRUCTURES, BlockModel
from camless.identification.identify import (
    IdentificationError,
    IdentificationSettings,
    holdout_mask,
    identify,
    spectra_errors,
)


def _rel(a, b):
    return np.max(np.abs(np.asarray(a) - np.asarray(b))) / np.max(np.abs(b))


def _h1_error(model: BlockModel, truth: BlockModel) -> float:
    return _rel(model.gfrf(F_HZ), truth.gfrf(F_HZ))


def test_exact_recovery_from_noise_free_harmonics(structure):
    truth = true_model(structure)
    res = identify(harmonic_set(truth))
    blk = res.block
    assert (blk.n, blk.m) == (3, 1)
    assert _rel(np.sort_complex(blk.poles), np.sort_complex(truth.block.poles)) <= 1e-8
    assert _rel(blk.zeros, truth.block.zeros) <= 1e-8
    assert blk.numerator[0] == 1.0 and blk.denominator[0] == 1.0
    c = res.models[structure].c
    np.testing.assert_allclose(c, truth.c, rtol=1e-8)
    assert res.sk.converged
    # the chosen order is the smallest exact one on the validation curve
    sel = res.selection
    assert sel.degree[sel.chosen] == 4 and sel.validation_rms[sel.chosen] < 1e-9
    assert np.all(sel.validation_rms[:3] > 1e-3)


def test_wrong_structure_fits_clearly_worse(structure):
    truth = true_model(structure)
    hs = harmonic_set(truth)
    res = identify(hs)
    held = res.held_out
    other = next(s for s in STRUCTURES if s != structure)
    right = spectra_errors(res.models[structure].spectra(hs.omega, hs.U), hs.Y, held)
    wrong = spectra_errors(res.models[other].spectra(hs.omega, hs.U), hs.Y, held)
    assert np.all(right < 1e-8)
    # every harmonic the static block shapes (0, 2, 3, 4) is off by > 1 %; the fundamental,
    # which both structures share to first order, is still worse
    assert np.all(wrong[[0, 2, 3, 4]] > 1e-2), wrong
    assert wrong[1] > 1e3 * right[1]


#: relative complex noise on every harmonic (std = level x |Y_m|).  Measured (mean of 3 seeds,
#: largest relative error of H1 = c1 G over 1-100 Hz):
#:
#:     noise      0        1e-4     1e-3     1e-2
#:     Wiener     0        1.2e-5   1.1e-4   2.4e-3
#:     Hammerst.  0        2.2e-5   2.1e-4   3.1e-3
#:
#: i.e. ~0.3 % at 1 % noise (300 tones average the noise down), growing ~10x per decade.
NOISE_TABLE = [0.0, 1e-4, 1e-3, 1e-2]


def test_recovery_error_grows_smoothly_with_noise(structure):
    truth = true_model(structure)
    rows = []
    for level in NOISE_TABLE:
        errs = []
        for seed in range(3):
            res = identify(harmonic_set(truth, level, seed))
            errs.append(_h1_error(res.models[structure], truth))
        rows.append(np.mean(errs))
    rows = np.array(rows)
    print(f"\n{structure}: noise -> H1 error", dict(zip(NOISE_TABLE, rows.round(6), strict=True)))
    assert rows[0] <= 1e-8
    assert np.all(np.diff(rows) > 0)                 # grows with the noise
    ratio = rows[2:] / rows[1:-1]                    # and about in proportion (x10 per decade)
    assert np.all((ratio > 3) & (ratio < 30)), ratio
    assert 1e-3 <= rows[-1] <= 3e-2                  # ~1 % at 1 % noise


def test_holdout_and_bad_sweeps():
    mask = holdout_mask(np.tile(F_HZ, 2), 4)
    assert mask.sum() == 50 and not mask[0] and not mask[99]
    truth = true_model("wiener")
    hs = harmonic_set(truth)
    few = hs.subset(hs.f_hz <= 5.0)
    with pytest.raises(IdentificationError, match="distinct frequencies"):
        identify(few, IdentificationSettings(max_degree=6))


def test_gfrfs_reproduce_the_spectra_through_3_10(structure):
    """(3.50)/(3.51) summed by the probing formula (3.10) give the closed forms (3.53)-(3.62)."""
    from math import comb
    model = true_model(structure)
    f = np.array([3.0, 25.0, 70.0])
    A = 1.25e-3
    U = -1j * A
    Y = np.zeros((f.size, 5), dtype=complex)
    for n in range(1, 5):
        for p in range(n + 1):
            m = 2 * p - n
            if m < 0:
                continue
            args = [f] * p + [-f] * (n - p)
            Y[:, m] += (comb(n, p) / 2 ** (n - 1) * model.gfrf(*args) * U ** p
                        * np.conj(U) ** (n - p))
    np.testing.assert_allclose(Y, model.spectra(2 * np.pi * f, np.full(f.size, U)), rtol=1e-12,
                               atol=1e-12 * abs(Y[:, 1]).max())
    # Wiener H2 is the product, Hammerstein H2 a function of the sum
    blk = true_block()
    if structure == "wiener":
        assert model.gfrf(10.0, 20.0) == pytest.approx(model.c[1] * blk.response(10.0)
                                                       * blk.response(20.0))
    else:
        assert model.gfrf(10.0, 20.0) == pytest.approx(model.c[1] * blk.response(30.0))
