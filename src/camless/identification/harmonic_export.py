"""Bring-your-own harmonics: a sweep given as complex harmonics with their uncertainty.

Instead of time records (camless.identification.records) a user may supply what a spectrum
analyser or their own DFT exports: per tone the input fundamental ``U`` and the output harmonics
``Y_0..Y_4`` (convention of (3.10): ``Y_0`` twice the mean, same time origin as ``U``) with the
standard error of each harmonic.  CSV, ``#`` comment lines allowed, one row per tone, header
exactly :data:`HARMONIC_COLUMNS`.  Every problem raises
:class:`~camless.identification.records.RecordError` naming the file, the tone (or line) and
what is wrong; the harmonics are rotated to ``U = -j|U|`` like extracted ones.
"""

from __future__ import annotations

import csv
import math
import os
from pathlib import Path

import numpy as np

from camless.identification.harmonics import HarmonicSet
from camless.identification.records import RecordError

__all__ = ["HARMONIC_COLUMNS", "is_harmonic_export", "read_harmonic_export"]

HARMONIC_COLUMNS = ("tone", "frequency_Hz", "amplitude_m", "U_re_m", "U_im_m",
                    *(f"Y{m}_{p}_m" for m in range(5) for p in ("re", "im")),
                    *(f"Y{m}_std_m" for m in range(5)))


def _rows(path: Path):
    with open(path, newline="") as fh:
        lines = [(n, line) for n, line in enumerate(fh, start=1)
                 if line.strip() and not line.lstrip().startswith("#")]
    return lines


def is_harmonic_export(path: str | os.PathLike) -> bool:
    """Whether ``path`` is a CSV whose header is :data:`HARMONIC_COLUMNS`."""
    path = Path(path)
    if path.suffix.lower() != ".csv" or not path.is_file():
        return False
    lines = _rows(path)
    return bool(lines) and tuple(h.strip() for h in lines[0][1].strip().split(",")) == \
        HARMONIC_COLUMNS


def read_harmonic_export(path: str | os.PathLike) -> HarmonicSet:
    """Read and check a harmonics CSV (module docstring) into a HarmonicSet."""
    path = Path(path)
    lines = _rows(path)
    if not lines or tuple(h.strip() for h in lines[0][1].strip().split(",")) != HARMONIC_COLUMNS:
        raise RecordError(f"{path}: header must be {','.join(HARMONIC_COLUMNS)}")
    rows = []
    seen = {}
    for (lineno, _), row in zip(lines[1:], csv.reader([ln for _, ln in lines[1:]]), strict=True):
        label = row[0].strip() if row else ""
        where = f"{path}: line {lineno}: tone {label!r}"
        if len(row) != len(HARMONIC_COLUMNS):
            raise RecordError(f"{where}: expected {len(HARMONIC_COLUMNS)} fields, got {len(row)}")
        vals = []
        for name, text in zip(HARMONIC_COLUMNS[1:], row[1:], strict=True):
            if not text.strip():
                raise RecordError(f"{where}: missing {name}")
            try:
                v = float(text)
            except ValueError:
                raise RecordError(f"{where}: {name} is not a number ({text!r})") from None
            if not math.isfinite(v):
                raise RecordError(f"{where}: {name} is NaN or inf")
            vals.append(v)
        f, amp = vals[0], vals[1]
        if f <= 0 or amp <= 0:
            raise RecordError(f"{where}: frequency and amplitude must be positive")
        U = complex(vals[2], vals[3])
        if U == 0:
            raise RecordError(f"{where}: the input fundamental U is zero")
        Y = np.array([complex(vals[4 + 2 * m], vals[5 + 2 * m]) for m in range(5)])
        std = np.array(vals[14:19])
        if np.any(std < 0):
            raise RecordError(f"{where}: a standard error is negative")
        if (f, amp) in seen:
            raise RecordError(f"{where}: same frequency and amplitude as tone {seen[(f, amp)]!r}")
        seen[(f, amp)] = label
        rot = np.exp(-1j * (np.angle(U) + np.pi / 2))
        rows.append((label, f, amp, -1j * abs(U), Y * rot ** np.arange(5), std))
    if len(rows) < 2:
        raise RecordError(f"{path}: {'empty' if not rows else 'single-tone'} sweep "
                          f"({len(rows)} tone(s)); identification needs several frequencies")
    rows.sort(key=lambda r: (r[2], r[1]))
    T = len(rows)
    std = np.array([r[5] for r in rows])
    return HarmonicSet(label=np.array([r[0] for r in rows], dtype=object),
                       f_hz=np.array([r[1] for r in rows]),
                       amplitude_m=np.array([r[2] for r in rows]),
                       U=np.array([r[3] for r in rows]), Y=np.array([r[4] for r in rows]),
                       noise=std, noise_scatter=np.full((T, 5), np.nan), noise_residual=std,
                       periods=np.zeros(T, dtype=int), drift=np.zeros(T))
