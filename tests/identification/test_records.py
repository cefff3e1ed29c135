"""Record files (HDF5 and CSV): the documented layouts read back, every bad record stops with one
error naming the file, the tone and what is wrong."""

import csv

import h5py
import numpy as np
import pytest

from camless.identification.harmonic_export import (
    HARMONIC_COLUMNS,
    is_harmonic_export,
    read_harmonic_export,
)
from camless.identification.harmonics import extract_harmonics
from camless.identification.records import CSV_COLUMNS, RecordError, read_records

FS = 2000.0


def tone(f, A=1e-3, periods=3.0, *, drift=0.0, fs=FS):
    t = np.arange(int(round(periods * fs / f))) / fs
    u = A * np.sin(2 * np.pi * f * t)
    y = (0.8 * A * (1 + drift * t * f) * np.sin(2 * np.pi * f * t - 0.3)
         + 0.05 * A * np.sin(4 * np.pi * f * t + 0.2) + 0.02 * A)
    return {"frequency_Hz": f, "amplitude_m": A, "sample_rate_Hz": fs, "u": u, "y": y}


def good_sweep():
    return {f"f{f:05.1f}": tone(f) for f in (5.0, 7.3, 12.0, 30.0)}


def write_h5(path, tones):
    with h5py.File(path, "w") as h5:
        g = h5.create_group("tones")
        for label, t in tones.items():
            tg = g.create_group(label)
            for k, v in t.items():
                if v is not None:
                    tg[k] = v
    return path


def write_csv(path, tones):
    with open(path, "w", newline="") as fh:
        fh.write("# test sweep\n")
        w = csv.writer(fh)
        w.writerow(CSV_COLUMNS)
        for label, t in tones.items():
            u, y = np.asarray(t["u"]), np.asarray(t["y"])
            n = max(u.size, y.size)
            for i in range(n):
                fs = "" if t["sample_rate_Hz"] is None else repr(float(t["sample_rate_Hz"]))
                w.writerow([label, repr(float(t["frequency_Hz"])), repr(float(t["amplitude_m"])),
                            fs, repr(float(u[i])) if i < u.size else "",
                            repr(float(y[i])) if i < y.size else ""])
    return path


WRITERS = {"h5": write_h5, "csv": write_csv}


def load(path):
    """What the harmonics stage does: read and check, then extract (steadiness)."""
    return extract_harmonics(read_records(path), source=str(path))


@pytest.mark.parametrize("fmt", ["h5", "csv"])
def test_good_sweep_reads_and_extracts(tmp_path, fmt):
    path = WRITERS[fmt](tmp_path / f"sweep.{fmt}", good_sweep())
    recs = read_records(path)
    assert [r.label for r in recs] == sorted(good_sweep())
    hs = load(path)
    np.testing.assert_allclose(hs.Y[:, 1], 0.8e-3 * np.exp(-0.3j) * -1j, rtol=1e-9)
    np.testing.assert_allclose(hs.Y[:, 0], 0.04e-3, rtol=1e-9)
    np.testing.assert_allclose(np.abs(hs.Y[:, 2]), 0.05e-3, rtol=1e-9)


def _nan(t):
    t["y"] = t["y"].copy()
    t["y"][5] = np.nan
    return t


def _inf(t):
    t["u"] = t["u"].copy()
    t["u"][7] = np.inf
    return t


def _short(t):
    t["y"] = t["y"][:-10]
    return t


BAD = {
    "nan": (lambda t: _nan(t), "NaN or inf"),
    "inf": (lambda t: _inf(t), "NaN or inf"),
    "lengths": (lambda t: _short(t), "lengths differ"),
    "periods": (lambda t: {**tone(12.0, periods=1.6)}, "fewer than two whole periods"),
    "unsteady": (lambda t: {**tone(12.0, periods=4, drift=0.05)}, "not periodic-steady"),
    "no_rate": (lambda t: {**t, "sample_rate_Hz": None}, "missing sample rate"),
}


@pytest.mark.parametrize("fmt", ["h5", "csv"])
@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_tone_names_file_tone_and_problem(tmp_path, fmt, case):
    tones = good_sweep()
    label = "f012.0"
    make, expect = BAD[case]
    tones[label] = make(dict(tones[label]))
    path = WRITERS[fmt](tmp_path / f"bad.{fmt}", tones)
    with pytest.raises(RecordError) as info:
        load(path)
    msg = str(info.value)
    assert str(path) in msg and f"tone {label!r}" in msg and expect in msg, msg


@pytest.mark.parametrize("fmt", ["h5", "csv"])
@pytest.mark.parametrize(("n", "word"), [(0, "empty"), (1, "single-tone")])
def test_empty_and_single_tone_sweeps(tmp_path, fmt, n, word):
    tones = dict(list(good_sweep().items())[:n])
    path = WRITERS[fmt](tmp_path / f"s.{fmt}", tones)
    with pytest.raises(RecordError, match=word) as info:
        read_records(path)
    assert str(path) in str(info.value)


def test_file_level_problems(tmp_path):
    with pytest.raises(RecordError, match="does not exist"):
        read_records(tmp_path / "none.h5")
    (tmp_path / "x.txt").write_text("1")
    with pytest.raises(RecordError, match="unknown record format"):
        read_records(tmp_path / "x.txt")
    (tmp_path / "h.csv").write_text("tone,f\n")
    with pytest.raises(RecordError, match="header must be"):
        read_records(tmp_path / "h.csv")
    with h5py.File(tmp_path / "n.h5", "w") as h5:
        h5["other"] = 1
    with pytest.raises(RecordError, match="no group /tones"):
        read_records(tmp_path / "n.h5")
    tones = good_sweep()
    tones["dup"] = tone(5.0)
    with pytest.raises(RecordError, match="same frequency and amplitude"):
        read_records(write_h5(tmp_path / "d.h5", tones))


# ------------------------------------------------------------------ harmonics export (CSV)


def _export(path, hs_rows):
    with open(path, "w", newline="") as fh:
        fh.write("# harmonics export\n")
        w = csv.writer(fh)
        w.writerow(HARMONIC_COLUMNS)
        w.writerows(hs_rows)
    return path


def _export_rows(tmp_path):
    """The good sweep's extracted harmonics, written with a time origin where U != -j|U|."""
    hs = load(write_h5(tmp_path / "s.h5", good_sweep()))
    rot = np.exp(0.7j)
    rows = []
    for i in range(hs.f_hz.size):
        U = hs.U[i] * rot
        Y = hs.Y[i, :5] * rot ** np.arange(5)
        rows.append([hs.label[i], hs.f_hz[i], hs.amplitude_m[i], U.real, U.imag,
                     *[v for y in Y for v in (y.real, y.imag)], *([1e-9] * 5)])
    return rows, hs


def test_harmonics_export_reads_back_the_extracted_harmonics(tmp_path):
    rows, hs = _export_rows(tmp_path)
    path = _export(tmp_path / "h.csv", rows)
    assert is_harmonic_export(path) and not is_harmonic_export(
        write_csv(tmp_path / "r.csv", good_sweep()))
    got = read_harmonic_export(path)
    np.testing.assert_allclose(got.Y, hs.Y[:, :5], rtol=1e-12, atol=1e-18)
    np.testing.assert_allclose(got.U, hs.U, rtol=1e-12)
    np.testing.assert_array_equal(got.noise, 1e-9)


@pytest.mark.parametrize(("col", "value", "expect"), [
    ("Y2_re_m", "nan", "NaN or inf"), ("Y3_std_m", "", "missing Y3_std_m"),
    ("Y1_std_m", "-1e-9", "negative"), ("U_re_m", "x", "not a number"),
])
def test_bad_harmonics_export(tmp_path, col, value, expect):
    rows, _ = _export_rows(tmp_path)
    rows[1][HARMONIC_COLUMNS.index(col)] = value
    path = _export(tmp_path / "h.csv", rows)
    with pytest.raises(RecordError) as info:
        read_harmonic_export(path)
    msg = str(info.value)
    assert str(path) in msg and f"tone {rows[1][0]!r}" in msg and expect in msg, msg
    single = _export(tmp_path / "one.csv", rows[:1])
    with pytest.raises(RecordError, match="single-tone"):
        read_harmonic_export(single)
