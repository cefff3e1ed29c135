"""The closed-form spectra (3.53)-(3.62) against the block systems simulated in the time domain.

Independent of the formulas: the Wiener system ``y = f(x)``, ``x`` the steady response of ``G``
to ``u = A sin(w t)``, and the Hammerstein system ``y = G f(u)`` (``G`` applied harmonic by
harmonic to the FFT of ``f(u)``) are sampled over one period and their Fourier coefficients read
in the convention of (3.10) (``Y_0`` twice the mean, ``y = Y_0/2 + sum Re(Y_m e^{j m w t})``).
A factor of 2 in the DC term, a wrong power of ``|G|`` or ``G(j k w)`` at the wrong ``k`` fails.
"""

import numpy as np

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
