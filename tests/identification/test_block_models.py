"""The closed-form spectra (3.53)-(3.62) against the block systems simulated in the time domain.

Independent of the formulas: the Wiener system ``y = f(x)``, ``x`` the steady response of ``G``
to ``u = A sin(w t)``, and the Hammerstein system ``y = G f(u)`` (``G`` applied harmonic by
harmonic to the FFT of ``f(u)``) are sampled over one period and their Fourier coefficients read
in the convention of (3.10) (``Y_0`` twice the mean, ``y = Y_0/2 + sum Re(Y_m e^{j m w t})``).
A factor of 2 in the DC term, a wrong power of ``|G|`` or ``G(j k w)`` at the wrong ``k`` fails.
"""

import numpy as np
import pytest

from camless.identification.block_models import BlockModel
from camless.identification.linear_block import LinearBlock

N_SAMPLES = 256          # one period; f(x) of degree 4 has harmonics 0..4, far below Nyquist


def _random_system(rng):
    n = int(rng.integers(1, 4))
    m = int(rng.integers(0, n + 1))
    poles = -rng.uniform(10.0, 1000.0, n) + 0j
    if n >= 2:
        wr, wi = rng.uniform(20.0, 200.0), rng.uniform(50.0, 500.0)
        poles[:2] = [-wr + 1j * wi, -wr - 1j * wi]
    zeros = -rng.uniform(10.0, 1000.0, m) + 0j
    c = rng.normal(size=4) * np.array([1.0, 30.0, 300.0, 3000.0])
    return LinearBlock(poles=poles, zeros=zeros), c


def _time_domain_harmonics(structure, block, c, f_hz, A):
    w = 2 * np.pi * f_hz
    t = np.arange(N_SAMPLES) / N_SAMPLES / f_hz
    u = A * np.sin(w * t)

    def poly(x):
        return c[0] * x + c[1] * x ** 2 + c[2] * x ** 3 + c[3] * x ** 4

    if structure == "wiener":
        y = poly(np.real(block(1j * w) * (-1j * A) * np.exp(1j * w * t)))
    else:
        k = np.fft.fftfreq(N_SAMPLES, 1.0 / N_SAMPLES)          # harmonic index
        y = np.real(np.fft.ifft(np.fft.fft(poly(u)) * block(1j * w * k)))
    Yf = np.fft.fft(y) / N_SAMPLES
    return np.concatenate([[2 * Yf[0].real], 2 * Yf[1:5]])


def test_closed_form_spectra_match_the_simulated_block_system(structure):
    rng = np.random.default_rng(12345)
    worst = 0.0
    for _ in range(30):
        block, c = _random_system(rng)
        f_hz, A = rng.uniform(1.0, 100.0), rng.uniform(0.2e-3, 2e-3)
        want = _time_domain_harmonics(structure, block, c, f_hz, A)
        got = BlockModel(structure, block, c).spectra(np.array([2 * np.pi * f_hz]),
                                                      np.array([-1j * A]))[0]
        worst = max(worst, np.max(np.abs(got - want)) / np.max(np.abs(want)))
    assert worst < 1e-12, worst


def _direct_gfrf(structure, num, den, c, f_hz):
    """(3.50)/(3.51) written out from the stored polynomials of G: c_n prod G(jw_i) (Wiener) or
    c_n G(j sum w_i) (Hammerstein) [m^(1-n)]."""
    def G(f):
        s = 2j * np.pi * f
        return np.polyval(num, s) / np.polyval(den, s)

    n = len(f_hz)
    if structure == "wiener":
        return c[n - 1] * np.prod([G(f) for f in f_hz])
    return c[n - 1] * G(sum(f_hz))


def test_stored_gfrf_grids_equal_3_50_3_51_at_random_points(repo, tmp_path):
    """The identification_gfrf stage on an identified.h5: H1, H2 and the H3 slice stored in
    gfrf.h5 equal (3.50)/(3.51) evaluated directly from the stored G and c."""
    import runpy
    from types import SimpleNamespace

    from ident_systems import harmonic_set, true_model

    from camless.artifacts import read_artifact, write_artifact
    from camless.identification.identify import identify
    from camless.identification.model_io import identified_data

    hs = harmonic_set(true_model("wiener"), 1e-3, seed=7)
    ident = write_artifact(tmp_path / "identified.h5", stage="identification_fit", params={},
                           **identified_data(identify(hs), hs))
    science = {"spectra": {"f_min_Hz": 1.0, "f_max_Hz": 200.0, "n_frequencies": 57},
               "gfrf": {"grid_f_max_Hz": 150.0, "n_grid": 31, "h3_f3_Hz": 25.0}}
    out = tmp_path / "gfrf.h5"
    fake = SimpleNamespace(input=SimpleNamespace(identified=str(ident)), output=[str(out)],
                           log=[str(tmp_path / "gfrf.log")], rule="identification_gfrf",
                           params=SimpleNamespace(science=science, code="test"))
    runpy.run_path(str(repo / "workflow/scripts/identification_gfrf.py"),
                   init_globals={"snakemake": fake})
    gf = read_artifact(out, stage="identification_gfrf")
    src = read_artifact(ident)
    f, grid = gf["f"], gf["grid_f"]
    assert f.size == 57 and grid.size == 31 and grid[0] == -150.0
    assert gf.units["wiener/H2"] == "1/mm" and gf.units["hammerstein/H3_slice"] == "1/mm^2"
    rng = np.random.default_rng(2026)
    for s in ("wiener", "hammerstein"):
        num, den, c = src[f"{s}/numerator"], src[f"{s}/denominator"], src[f"{s}/c"]
        H1, H2, H3 = gf[f"{s}/H1"], gf[f"{s}/H2"], gf[f"{s}/H3_slice"]
        assert H2.shape == H3.shape == (31, 31)
        for k in rng.integers(0, f.size, 5):
            assert H1[k] == pytest.approx(_direct_gfrf(s, num, den, c, [f[k]]), rel=1e-10)
        for i, j in rng.integers(0, grid.size, (8, 2)):
            want2 = _direct_gfrf(s, num, den, c, [grid[i], grid[j]]) * 1e-3      # 1/m -> 1/mm
            want3 = _direct_gfrf(s, num, den, c, [grid[i], grid[j], 25.0]) * 1e-6
            assert H2[i, j] == pytest.approx(want2, rel=1e-10)
            assert H3[i, j] == pytest.approx(want3, rel=1e-10)
    # the two structures' H2 differ off the axes (a swapped structure would fail above)
    assert not np.allclose(gf["wiener/H2"], gf["hammerstein/H2"])
