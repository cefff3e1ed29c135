"""Figures of the actuator strand (thesis chapter 3)."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from camless.plots._style import new_figure

__all__ = ["plot_h1"]


def plot_h1(f_hz: np.ndarray, h1: np.ndarray, f_res_hz: float | None = None) -> Figure:
    """Fig. 3.5(a): magnitude and phase of the first-order GFRF ``H1(jw)`` over 1-100 Hz.

    Parameters
    ----------
    f_hz : array
        Frequencies [Hz].
    h1 : complex array
        ``H1(j 2 pi f)`` (output piston position per input reference, m/m).
    f_res_hz : float, optional
        Resonance frequency to mark.
    """
    fig, (ax_mag, ax_ph) = new_figure(2, 1, height_in=4.6, sharex=True)
    ax_mag.plot(f_hz, np.abs(h1), color="C0", lw=1.5, label=r"$|H_1(j\omega)|$")
    if f_res_hz is not None:
        ax_mag.axvline(f_res_hz, color="C3", ls="--", lw=1,
                       label=f"peak {f_res_hz:.2f} Hz")
    ax_mag.set_ylabel(r"$|H_1|$ [m/m]")
    ax_mag.set_title("First-order GFRF of the stabilized actuator (thesis Fig. 3.5a)")
    ax_mag.legend(loc="upper right")
    ax_ph.plot(f_hz, np.degrees(np.unwrap(np.angle(h1))), color="C1", lw=1.5,
               label=r"$\angle H_1(j\omega)$")
    ax_ph.legend(loc="upper right")
    ax_ph.set_ylabel(r"$\angle H_1$ [deg]")
    ax_ph.set_xlabel("frequency [Hz]")
    ax_ph.set_xlim(f_hz[0], f_hz[-1])
    return fig
