"""DFT amplitudes, harmonics and the Gaussian STFT (4.11) read the amplitudes of known signals."""

import numpy as np

from camless.spectral import amplitude_spectrum, gaussian_window, harmonics, stft

DT = 1e-4


def test_dft_and_harmonics_read_known_amplitudes():
    t = np.arange(10000) * DT  # 1 s: whole periods of 10 Hz
    x = 0.3 + 1.5 * np.cos(2 * np.pi * 10 * t + 0.2) + 0.01 * np.sin(2 * np.pi * 30 * t)
    f, A = amplitude_spectrum(x, DT)
    for fr, a in ((0, 0.3), (10, 1.5), (30, 0.01)):
        assert abs(A[np.argmin(np.abs(f - fr))] - a) < 1e-12
    X = harmonics(x, DT, 10.0, 3)
    np.testing.assert_allclose(np.abs(X), [0.3, 1.5, 0, 0.01], atol=1e-12)
    np.testing.assert_allclose(np.angle(X[1]), 0.2, atol=1e-12)
    # phases are relative to t = 0 when the window starts later
    X2 = harmonics(x[2000:], DT, 10.0, 1, t0_s=0.2)
    np.testing.assert_allclose(np.angle(X2[1]), 0.2, atol=1e-12)


def test_stft_of_a_stationary_cosine_and_a_chirp():
    assert gaussian_window(0.0, 0.1) == 1.0
    t = np.arange(40000) * DT
    x = 0.7 * np.cos(2 * np.pi * 12 * t)
    f = np.linspace(0, 40, 161)
    Y = np.abs(stft(x, DT, [2.0], f, 0.1))[0]
    assert abs(Y[np.argmin(np.abs(f - 12))] - 0.7) < 1e-3
    assert Y[np.argmin(np.abs(f - 30))] < 1e-6
    # chirp 5 -> 9 Hz: the STFT peak follows the instantaneous frequency
    chirp = np.cos(2 * np.pi * (5 * t + 0.5 * 1.0 * t**2))
    Yc = np.abs(stft(chirp, DT, [1.0, 3.0], f, 0.1))
    np.testing.assert_allclose(f[np.argmax(Yc, axis=1)], [6.0, 8.0], atol=0.25)
