"""camless.artifacts: provenance, units, determinism, atomicity, clear read errors."""

import hashlib
import os

import h5py
import numpy as np
import pytest

from camless import __version__
from camless.artifacts import (
    ArtifactError,
    Data,
    atomic_open,
    dataset_sha256,
    params_sha256,
    read_artifact,
    write_artifact,
)

PARAMS = {"k_st_A_per_m": 100.0, "grid": {"n": 5, "f": [1.0, 2.0]}, "name": "x"}


def _write(path, **kw):
    data = {
        "f": Data(np.linspace(1, 100, 7), "Hz", "grid"),
        "H": Data(np.exp(1j * np.arange(7.0)), "m/m"),
        "group/matrix": Data(np.eye(3), "1/s"),
        "group/labels": Data(["x_p", "v_p"], ""),
        "flag": Data(True, ""),
    }
    return write_artifact(path, stage="demo", params=kw.get("params", PARAMS), data=data,
                          attrs={"status": "ok"}, code_sha256="abc")


def _sha(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_roundtrip_provenance_and_units(tmp_path):
    p = _write(tmp_path / "a.h5")
    art = read_artifact(p, stage="demo", require=["f", "group/matrix"])
    assert art.stage == "demo"
    assert art.params == PARAMS
    assert art.attrs["camless_version"] == __version__
    assert art.attrs["params_sha256"] == params_sha256(PARAMS)
    assert art.attrs["code_sha256"] == "abc"
    assert art.attrs["status"] == "ok"
    np.testing.assert_array_equal(art["H"], np.exp(1j * np.arange(7.0)))
    assert list(art["group/labels"]) == ["x_p", "v_p"]
    assert art.units == {"f": "Hz", "H": "m/m", "group/matrix": "1/s", "group/labels": "",
                         "flag": ""}
    with h5py.File(p) as h5:  # every dataset carries a units attribute
        names = []
        h5.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
        assert all("units" in h5[n].attrs for n in names)


def test_params_hash_is_order_independent():
    a = {"a": 1, "b": {"c": 2, "d": 3}}
    b = {"b": {"d": 3, "c": 2}, "a": 1}
    assert params_sha256(a) == params_sha256(b)
    assert params_sha256(a) != params_sha256({"a": 2, "b": {"c": 2, "d": 3}})


def test_same_input_same_bytes(tmp_path):
    p1 = _write(tmp_path / "one.h5")
    os.utime(p1, (0, 0))
    p2 = _write(tmp_path / "two.h5")
    assert _sha(p1) == _sha(p2)
    p3 = _write(tmp_path / "three.h5", params={**PARAMS, "k_st_A_per_m": 101.0})
    assert _sha(p3) != _sha(p1)


def test_failed_write_leaves_nothing_and_keeps_old_file(tmp_path):
    p = _write(tmp_path / "a.h5")
    before = _sha(p)
    with pytest.raises(TypeError):
        write_artifact(p, stage="demo", params={}, data={"bad": Data({"not": "array"}, "")})
    assert _sha(p) == before  # the previous complete file is untouched
    assert sorted(x.name for x in tmp_path.iterdir()) == ["a.h5"]  # no temporary left
    with pytest.raises(TypeError):
        write_artifact(tmp_path / "new.h5", stage="demo", params={}, data={"x": np.ones(2)})
    assert not (tmp_path / "new.h5").exists()


def test_missing_file(tmp_path):
    with pytest.raises(ArtifactError, match=r"nope\.h5: artifact does not exist"):
        read_artifact(tmp_path / "nope.h5")


def test_truncated_file(tmp_path):
    p = _write(tmp_path / "a.h5")
    cut = tmp_path / "cut.h5"
    cut.write_bytes(p.read_bytes()[: p.stat().st_size // 2])
    with pytest.raises(ArtifactError, match=r"cut\.h5: truncated or corrupt"):
        read_artifact(cut)


def test_not_hdf5(tmp_path):
    p = tmp_path / "text.h5"
    p.write_text("claim,value\n")
    with pytest.raises(ArtifactError, match=r"text\.h5: not an HDF5 file"):
        read_artifact(p)


def test_foreign_hdf5_without_provenance(tmp_path):
    p = tmp_path / "foreign.h5"
    with h5py.File(p, "w") as h5:
        h5["x"] = np.ones(3)
    with pytest.raises(ArtifactError, match=r"foreign\.h5: missing provenance attribute"):
        read_artifact(p)


def test_wrong_stage(tmp_path):
    p = _write(tmp_path / "a.h5")
    with pytest.raises(ArtifactError, match=r"a\.h5: written by stage 'demo', expected other"):
        read_artifact(p, stage="other")
    read_artifact(p, stage=["other", "demo"])


def test_missing_dataset(tmp_path):
    p = _write(tmp_path / "a.h5")
    with pytest.raises(ArtifactError, match=r"a\.h5: missing dataset\(s\) gain"):
        read_artifact(p, stage="demo", require=["f", "gain"])
    art = read_artifact(p)
    with pytest.raises(ArtifactError, match="no dataset 'zzz'"):
        art["zzz"]


def test_read_only(tmp_path):
    p = _write(tmp_path / "a.h5")
    before = _sha(p)
    read_artifact(p)
    assert _sha(p) == before


def test_killed_writer_leaves_no_file_that_looks_whole(tmp_path):
    """SIGKILL during a large write: the final name never appears (only a hidden temporary)."""
    import signal
    import subprocess
    import sys
    import time

    target = tmp_path / "big.h5"
    code = (
        "import numpy as np\n"
        "from camless.artifacts import Data, write_artifact\n"
        f"write_artifact({str(target)!r}, stage='big', params={{}},\n"
        "    data={f'x{i}': Data(np.random.default_rng(i).random(2_000_000), '1')\n"
        "          for i in range(40)})\n"
    )
    proc = subprocess.Popen([sys.executable, "-c", code])
    deadline = time.monotonic() + 60
    while not list(tmp_path.glob(".big.h5.*.tmp")) and time.monotonic() < deadline:
        time.sleep(0.01)
    time.sleep(0.2)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert proc.returncode == -signal.SIGKILL, "the writer finished before it could be killed"
    assert not target.exists()
    with pytest.raises(ArtifactError, match="does not exist"):
        read_artifact(target)
    # the rerun (rerun-incomplete) replaces it and sweeps the stale temporary away
    write_artifact(target, stage="big", params={}, data={"x": Data(np.ones(3), "1")})
    assert read_artifact(target, stage="big")["x"].size == 3
    assert [p.name for p in tmp_path.iterdir()] == ["big.h5"]


def _flip_byte_in_dataset(path, name, index=3):
    """Flip one byte inside a dataset's stored values, leaving every HDF5 header intact."""
    with h5py.File(path, "r") as h5:
        offset = h5[name].id.get_offset()
    assert offset is not None, f"{name} has no contiguous storage"
    raw = bytearray(path.read_bytes())
    raw[offset + index] ^= 0xFF
    path.write_bytes(bytes(raw))


@pytest.mark.parametrize("name", ["f", "H", "group/matrix"])
def test_flipped_bytes_inside_a_dataset_are_detected(tmp_path, name):
    p = _write(tmp_path / "a.h5")
    _flip_byte_in_dataset(p, name)
    with h5py.File(p) as h5:  # the file still opens: the damage is in the values only
        h5[name][()]
    with pytest.raises(ArtifactError) as info:
        read_artifact(p)
    msg = str(info.value)
    assert f"a.h5: dataset {name!r} is corrupt" in msg
    assert f"snakemake --forcerun {p}" in msg


def test_every_dataset_carries_its_checksum(tmp_path):
    p = _write(tmp_path / "a.h5")
    art = read_artifact(p)
    with h5py.File(p) as h5:
        for name, values in art.data.items():
            assert h5[name].attrs["sha256"] == dataset_sha256(values)


def test_truncated_file_names_the_rebuild_command(tmp_path):
    p = _write(tmp_path / "a.h5")
    cut = tmp_path / "cut.h5"
    cut.write_bytes(p.read_bytes()[: p.stat().st_size * 3 // 4])
    with pytest.raises(ArtifactError, match=r"cut\.h5: truncated or corrupt.*snakemake "
                                            r"--forcerun .*cut\.h5"):
        read_artifact(cut)


@pytest.mark.parametrize(("umask", "mode"), [(0o022, 0o644), (0o002, 0o664), (0o077, 0o600)])
def test_outputs_get_the_permissions_the_umask_allows(tmp_path, umask, mode):
    old = os.umask(umask)
    try:
        p = _write(tmp_path / "a.h5")
        with atomic_open(tmp_path / "t.csv", newline="") as fh:
            fh.write("a,b\n")
    finally:
        os.umask(old)
    assert p.stat().st_mode & 0o777 == mode
    assert (tmp_path / "t.csv").stat().st_mode & 0o777 == mode


def test_atomic_open_leaves_nothing_on_failure_and_keeps_old_file(tmp_path):
    target = tmp_path / "t.csv"
    target.write_text("old\n")
    with pytest.raises(RuntimeError), atomic_open(target) as fh:
        fh.write("half a tab")
        raise RuntimeError("killed")
    assert target.read_text() == "old\n"
    assert [q.name for q in tmp_path.iterdir()] == ["t.csv"]


def test_verify_names_damaged_files_and_prints_the_forcerun_line(tmp_path, capsys):
    from camless.verify import main

    results = tmp_path / "results"
    good = _write(results / "s/good.h5")
    bad = _write(results / "s/bad.h5")
    _flip_byte_in_dataset(bad, "f")
    (results / "s/fig.png").write_bytes(b"\x89PNG\r\n\x1a\n" + b"x" * 20)  # no IEND: truncated
    (results / "logs").mkdir()
    (results / "logs/x.png").write_bytes(b"not checked")
    assert main([str(results)]) == 1
    out = capsys.readouterr().out
    assert f"{bad}: dataset 'f' is corrupt" in out and "fig.png: truncated PNG" in out
    assert str(good) not in out.replace(str(bad), "")
    assert out.strip().splitlines()[-1] == (
        f"snakemake --forcerun {bad} {results / 's/fig.png'}")
    bad.unlink()
    (results / "s/fig.png").unlink()
    assert main([str(results)]) == 0
    assert "all 1 outputs" in capsys.readouterr().out


def test_verify_reports_orphans_apart_and_never_forceruns_them(tmp_path, capsys):
    """A file no rule writes gets the ``rm`` line, not the ``--forcerun`` line."""
    from camless.verify import main

    results = tmp_path / "results"
    good = _write(results / "s/good.h5")
    bad = _write(results / "s/bad.h5")
    _flip_byte_in_dataset(bad, "f")
    stale = _write(results / "old/renamed.h5")
    summary = tmp_path / "summary.tsv"
    summary.write_text("output_file\tdate\trule\tlog-file(s)\tstatus\tplan\n"
                       "results/s/good.h5\t-\tr\t\tok\tno update\n"
                       "results/s/bad.h5\t-\tr\t\tok\tno update\n")
    assert main([str(results), "--summary", str(summary)]) == 1
    lines = capsys.readouterr().out.strip().splitlines()
    assert f"ORPHANED {stale}: no rule of this workflow writes it" in "\n".join(lines)
    assert f"rm {stale}" in lines
    assert lines[-1] == f"snakemake --forcerun {bad}"
    assert str(good) not in "\n".join(lines)
    bad.unlink()
    report = results / "report.html"
    report.write_text("<html></html>")
    assert main([str(results), "--summary", str(summary),
                 "--also-output", "results/report.html"]) == 0  # orphans alone do not fail
    out = capsys.readouterr().out
    assert "1 orphaned file(s)" in out and "all 2 outputs" in out and "report.html" not in out
    summary.write_text("not a summary\n")
    assert main([str(results), "--summary", str(summary)]) == 2
    assert "not a `snakemake --summary` table" in capsys.readouterr().err
