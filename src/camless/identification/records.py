"""Sine-sweep records: the measured input and output of each tone, section 3.4.3.

A record is what a data-acquisition system stores for one tone of the sweep (3.52): the sampled
input ``u`` and output ``y`` (piston position deviation from rest, the thesis's
``y = x_p - x_peq``) over whole periods after the transient, the sample rate, the tone frequency
and its commanded amplitude.  Two file formats, both read by :func:`read_records`:

HDF5 (``.h5``/``.hdf5``), one group per tone under ``/tones``::

    /tones/<label>/u               float (N,)  m    sampled input
    /tones/<label>/y               float (N,)  m    sampled output
    /tones/<label>/frequency_Hz    scalar      Hz   tone frequency
    /tones/<label>/amplitude_m     scalar      m    commanded amplitude A of u = A sin(2 pi f t)
    /tones/<label>/sample_rate_Hz  scalar      Hz

CSV (``.csv``), one row per sample, ``#`` comment lines allowed, header exactly
``tone,frequency_Hz,amplitude_m,sample_rate_Hz,u_m,y_m``; ``tone`` is a label, the next three
columns repeat the tone's constants on every row.

The synthetic experiment writes the HDF5 layout (through camless.artifacts), so user records and
ours go through the same reader and the same checks; a user's file carries no camless
provenance, so it is read with h5py directly rather than camless.artifacts.read_artifact.
Every problem raises :class:`RecordError` naming the file, the tone and what is wrong.
"""

from __future__ import annotations

import csv
import math
import os
from dataclasses import dataclass
from pathlib import Path

import h5py
import numpy as np

__all__ = ["CSV_COLUMNS", "RecordError", "ToneRecord", "read_records"]

CSV_COLUMNS = ("tone", "frequency_Hz", "amplitude_m", "sample_rate_Hz", "u_m", "y_m")


class RecordError(ValueError):
    """A record file or one of its tones is unusable; the message names file, tone, problem."""


@dataclass(frozen=True)
class ToneRecord:
    """One tone's measurement.

    Attributes
    ----------
    label : str
    f_hz : float
        Tone frequency [Hz].
    amplitude_m : float
        Commanded amplitude [m].
    sample_rate_hz : float
    u, y : ndarray, shape (N,)
        Sampled input and output [m].
    """

    label: str
    f_hz: float
    amplitude_m: float
    sample_rate_hz: float
    u: np.ndarray
    y: np.ndarray

    @property
    def samples_per_period(self) -> float:
        return self.sample_rate_hz / self.f_hz

    @property
    def whole_periods(self) -> int:
        return int(math.floor(self.u.size / self.samples_per_period + 1e-9))


def _positive(value, what: str, where: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise RecordError(f"{where}: {what} is not a number ({value!r})") from None
    if not (math.isfinite(v) and v > 0):
        raise RecordError(f"{where}: {what} must be positive and finite, got {value!r}")
    return v


def _check_tone(path: Path, label: str, f, amp, fs, u, y) -> ToneRecord:
    where = f"{path}: tone {label!r}"
    if fs is None or (isinstance(fs, str) and not fs.strip()):
        raise RecordError(f"{where}: missing sample rate")
    if f is None or (isinstance(f, str) and not f.strip()):
        raise RecordError(f"{where}: missing frequency")
    if amp is None or (isinstance(amp, str) and not amp.strip()):
        raise RecordError(f"{where}: missing amplitude")
    fs = _positive(fs, "sample rate", where)
    f = _positive(f, "frequency", where)
    amp = _positive(amp, "amplitude", where)
    u = np.asarray(u, dtype=float).ravel()
    y = np.asarray(y, dtype=float).ravel()
    if u.size != y.size:
        raise RecordError(f"{where}: input and output lengths differ ({u.size} vs {y.size} "
                          "samples)")
    for name, arr in (("input", u), ("output", y)):
        bad = np.flatnonzero(~np.isfinite(arr))
        if bad.size:
            raise RecordError(f"{where}: {name} has {bad.size} NaN or inf sample(s), first at "
                              f"index {bad[0]}")
    if f >= fs / 2:
        raise RecordError(f"{where}: frequency {f:g} Hz is not below the Nyquist frequency "
                          f"{fs / 2:g} Hz")
    rec = ToneRecord(label, f, amp, fs, u, y)
    if rec.whole_periods < 2:
        raise RecordError(f"{where}: fewer than two whole periods ({u.size} samples, "
                          f"{rec.samples_per_period:.4g} per period)")
    return rec


def _scalar(group, name: str, path: Path, label: str):
    if name not in group:
        return None
    value = group[name][()]
    arr = np.asarray(value)
    if arr.size != 1:
        raise RecordError(f"{path}: tone {label!r}: {name} must be a scalar, got shape "
                          f"{arr.shape}")
    return arr.reshape(()).item()


def _read_hdf5(path: Path) -> list[ToneRecord]:
    try:
        h5 = h5py.File(path, "r")
    except OSError as exc:
        raise RecordError(f"{path}: not a readable HDF5 file ({exc})") from None
    with h5:
        if "tones" not in h5 or not isinstance(h5["tones"], h5py.Group):
            raise RecordError(f"{path}: no group /tones (see docs/artifacts.md, records)")
        out = []
        for label in sorted(h5["tones"]):
            g = h5["tones"][label]
            for name in ("u", "y"):
                if name not in g:
                    raise RecordError(f"{path}: tone {label!r}: missing dataset {name}")
            out.append(_check_tone(
                path, label, _scalar(g, "frequency_Hz", path, label),
                _scalar(g, "amplitude_m", path, label),
                _scalar(g, "sample_rate_Hz", path, label), g["u"][()], g["y"][()]))
    return out


def _read_csv(path: Path) -> list[ToneRecord]:
    with open(path, newline="") as fh:
        lines = [(n, line) for n, line in enumerate(fh, start=1)
                 if line.strip() and not line.lstrip().startswith("#")]
    if not lines:
        raise RecordError(f"{path}: empty sweep (no header, no tones)")
    reader = csv.reader([line for _, line in lines])
    header = [h.strip() for h in next(reader)]
    if tuple(header) != CSV_COLUMNS:
        raise RecordError(f"{path}: line {lines[0][0]}: header must be "
                          f"{','.join(CSV_COLUMNS)}, got {','.join(header)}")
    tones: dict[str, dict] = {}
    for (lineno, _), row in zip(lines[1:], reader, strict=True):
        if len(row) != len(CSV_COLUMNS):
            raise RecordError(f"{path}: line {lineno}: expected {len(CSV_COLUMNS)} fields, got "
                              f"{len(row)}")
        label = row[0].strip()
        t = tones.setdefault(label, {"const": tuple(c.strip() for c in row[1:4]), "u": [],
                                     "y": [], "line": lineno})
        if tuple(c.strip() for c in row[1:4]) != t["const"]:
            raise RecordError(f"{path}: line {lineno}: tone {label!r}: frequency, amplitude or "
                              f"sample rate changes within the tone")
        for key, text in (("u", row[4]), ("y", row[5])):
            if not text.strip():            # a missing sample: the lengths will differ
                continue
            try:
                t[key].append(float(text))
            except ValueError:
                raise RecordError(f"{path}: line {lineno}: tone {label!r}: {key} is not a "
                                  f"number ({text!r})") from None
    out = []
    for label, t in tones.items():
        f, amp, fs = t["const"]
        out.append(_check_tone(path, label, f or None, amp or None, fs or None, t["u"], t["y"]))
    return out


def read_records(path: str | os.PathLike) -> list[ToneRecord]:
    """Read and check every tone of a sweep from an HDF5 or CSV file (module docstring).

    Raises
    ------
    RecordError
        Missing file, unknown format, empty or single-tone sweep, a repeated (frequency,
        amplitude) tone, or any per-tone problem of :func:`_check_tone` (missing sample rate,
        NaN or inf, mismatched lengths, fewer than two whole periods).  Steadiness is checked
        by the harmonic extraction (camless.identification.harmonics).
    """
    path = Path(path)
    if not path.is_file():
        raise RecordError(f"{path}: record file does not exist")
    suffix = path.suffix.lower()
    if suffix in (".h5", ".hdf5"):
        records = _read_hdf5(path)
    elif suffix == ".csv":
        records = _read_csv(path)
    else:
        raise RecordError(f"{path}: unknown record format {suffix!r} (use .h5, .hdf5 or .csv)")
    if len(records) < 2:
        raise RecordError(f"{path}: {'empty' if not records else 'single-tone'} sweep "
                          f"({len(records)} tone(s)); identification needs several frequencies")
    seen: dict[tuple[float, float], str] = {}
    for r in records:
        key = (r.f_hz, r.amplitude_m)
        if key in seen:
            raise RecordError(f"{path}: tone {r.label!r}: same frequency and amplitude as tone "
                              f"{seen[key]!r}")
        seen[key] = r.label
    return records


def records_data(records: list[ToneRecord], invalid=()) -> dict:
    """Datasets of the HDF5 record layout (module docstring) for camless.artifacts.write_artifact.

    ``invalid`` (objects with ``f_hz``, ``amplitude_m``, ``reason``) go to ``/invalid``: tones
    without a record, with the reason.
    """
    from camless.artifacts import Data

    out = {}
    for r in records:
        g = f"tones/{r.label}"
        out[f"{g}/u"] = Data(r.u, "m", "sampled input u")
        out[f"{g}/y"] = Data(r.y, "m", "sampled output y = x_p - rest position")
        out[f"{g}/frequency_Hz"] = Data(r.f_hz, "Hz", "tone frequency")
        out[f"{g}/amplitude_m"] = Data(r.amplitude_m, "m", "commanded amplitude A")
        out[f"{g}/sample_rate_Hz"] = Data(r.sample_rate_hz, "Hz", "sample rate")
    inv = list(invalid)
    out["invalid/f"] = Data(np.array([t.f_hz for t in inv], dtype=float), "Hz",
                            "tones without a record")
    out["invalid/amplitude"] = Data(np.array([t.amplitude_m for t in inv], dtype=float), "m",
                                    "their amplitudes")
    out["invalid/reason"] = Data([t.reason for t in inv] or [""], "",
                                 "why (empty entry: no invalid tone)")
    return out


def read_invalid(path: str | os.PathLike) -> list[tuple[float, float, str]]:
    """``(f_hz, amplitude_m, reason)`` of the tones listed in ``/invalid`` of an HDF5 record
    file (empty for CSV files or files without the group)."""
    path = Path(path)
    if path.suffix.lower() not in (".h5", ".hdf5"):
        return []
    with h5py.File(path, "r") as h5:
        if "invalid" not in h5:
            return []
        g = h5["invalid"]
        f = np.atleast_1d(g["f"][()])
        a = np.atleast_1d(g["amplitude"][()])
        reasons = [r.decode() if isinstance(r, bytes) else str(r)
                   for r in np.atleast_1d(g["reason"][()])]
    return [(float(fi), float(ai), reasons[i]) for i, (fi, ai) in enumerate(zip(f, a,
                                                                              strict=True))]
