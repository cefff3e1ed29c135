"""HDF5 artifacts: provenance, units, atomic and deterministic writes.

Every stage of the pipeline writes exactly one HDF5 file through :func:`write_artifact`
and every stage reads its inputs through :func:`read_artifact`.  The layout is::

    /                      attrs: stage, camless_version, params_json, params_sha256,
                                  code_sha256 (optional), plus stage-specific scalars
    /<name>                dataset, attrs: units (always), sha256 (always), description
    /<group>/<name>        datasets may live in groups ("group/name" keys)

Writes go to a temporary file in the destination folder followed by :func:`os.replace`,
so a killed job never leaves a half-written file under the final name; the file gets the
permissions the umask allows (0644 under the usual 022), not the temporary's 0600.  No time
stamps are stored (``track_times=False`` on every object), so the same parameters give the same
bytes.

Every dataset carries the sha256 of its values (:func:`dataset_sha256`), and
:func:`read_artifact` recomputes it: bytes flipped inside a dataset, with the HDF5 header
intact, fail the read with the file and the dataset named instead of flowing downstream.
:func:`verify_artifact` checks a file without loading it into an :class:`Artifact`
(``camless verify`` runs it over ``results/``).  Every read error says how to rebuild the file
(``snakemake --forcerun <file>``).
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import tempfile
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from camless import __version__

__all__ = [
    "Artifact",
    "ArtifactError",
    "Data",
    "atomic_open",
    "canonical_json",
    "dataset_sha256",
    "params_sha256",
    "read_artifact",
    "rebuild_hint",
    "verify_artifact",
    "write_artifact",
]


class ArtifactError(RuntimeError):
    """An artifact is missing, unreadable, truncated, corrupt, of the wrong stage or incomplete.

    The message names the file (and the dataset where one is at fault) and ends with the
    command that rebuilds the file.
    """


def rebuild_hint(path: str | os.PathLike) -> str:
    """The command that rebuilds ``path`` and everything downstream of it."""
    return (f"rebuild it with: snakemake --forcerun {path} (add the --workflow-profile / "
            f"--configfile options of your run)")


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _publish(tmp: Path, path: Path) -> None:
    """fsync ``tmp``, give it the permissions the umask allows, and move it to ``path``."""
    with open(tmp, "rb+") as fh:
        os.fsync(fh.fileno())
    os.chmod(tmp, 0o666 & ~_umask())
    os.replace(tmp, path)


@contextlib.contextmanager
def atomic_open(path: str | os.PathLike, mode: str = "w", **kwargs: Any) -> Iterator[Any]:
    """Open a temporary file beside ``path`` for writing; on success it replaces ``path``.

    For the text outputs of a stage (CSV tables, HTML): a killed job leaves no half file under
    the final name, and the file gets the permissions the umask allows.  ``kwargs`` go to
    :func:`open` (``newline=""`` for :mod:`csv`, ``encoding``).
    """
    if "w" not in mode:
        raise ValueError(f"atomic_open writes; mode {mode!r} has no 'w'")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        if "b" not in mode:
            kwargs.setdefault("encoding", "utf-8")
        with open(tmp, mode, **kwargs) as fh:
            yield fh
        _publish(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


@dataclass(frozen=True)
class Data:
    """One dataset to write: values, their unit and an optional description.

    Parameters
    ----------
    values : array_like
        Numeric (real or complex), boolean or string array.
    units : str
        Unit string (``"Hz"``, ``"m"``, ``"1"`` for dimensionless, ``""`` for non-physical).
    description : str, optional
        One line saying what the dataset holds.
    """

    values: Any
    units: str
    description: str = ""


def _to_jsonable(value: Any) -> Any:
    if isinstance(value, Mapping):
        return {str(k): _to_jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_to_jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return _to_jsonable(value.tolist())
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, Path):
        return str(value)
    if isinstance(value, float) and not np.isfinite(value):
        return repr(value)
    return value


def canonical_json(params: Mapping[str, Any]) -> str:
    """Serialize parameters canonically: sorted keys, no whitespace, plain types."""
    return json.dumps(_to_jsonable(params), sort_keys=True, separators=(",", ":"))


def params_sha256(params: Mapping[str, Any]) -> str:
    """sha256 hex digest of :func:`canonical_json` of ``params``."""
    return hashlib.sha256(canonical_json(params).encode()).hexdigest()


def dataset_sha256(values: Any) -> str:
    """sha256 of a dataset's values as :func:`read_artifact` returns them.

    Numbers: dtype (little-endian), shape and the C-ordered bytes; strings: shape and each
    item's UTF-8 bytes with its length.  Stored in the dataset's ``sha256`` attribute.
    """
    arr = np.asarray(values)
    digest = hashlib.sha256()
    if arr.dtype.kind in "OUS":
        digest.update(f"str{arr.shape}".encode())
        for item in arr.ravel():
            raw = item.encode() if isinstance(item, str) else bytes(item)
            digest.update(len(raw).to_bytes(8, "little"))
            digest.update(raw)
    else:
        arr = np.ascontiguousarray(arr, dtype=arr.dtype.newbyteorder("<"))
        digest.update(f"{arr.dtype.str}{arr.shape}".encode())
        digest.update(arr.tobytes())
    return digest.hexdigest()


def _write_dataset(h5: h5py.File, name: str, item: Data) -> None:
    values = item.values
    if isinstance(values, str) or (
        isinstance(values, (list, tuple, np.ndarray)) and np.asarray(values).dtype.kind in "UO"
    ):
        arr = np.asarray(values, dtype=object)
        dtype = h5py.string_dtype("utf-8")
        arr = arr.astype(str).astype(object)
        dset = h5.create_dataset(name, data=arr, dtype=dtype, track_times=False)
    else:
        arr = np.asarray(values)
        if arr.dtype.kind not in "biufc":
            raise TypeError(f"dataset {name!r}: unsupported dtype {arr.dtype}")
        dset = h5.create_dataset(name, data=arr, track_times=False)
    dset.attrs["units"] = item.units
    dset.attrs["sha256"] = dataset_sha256(arr)
    if item.description:
        dset.attrs["description"] = item.description


def _ensure_groups(h5: h5py.File, name: str) -> None:
    parts = name.strip("/").split("/")[:-1]
    path = ""
    for part in parts:
        path = f"{path}/{part}"
        if path not in h5:
            # low-level creation so that the group carries no modification times
            gcpl = h5py.h5p.create(h5py.h5p.GROUP_CREATE)
            gcpl.set_obj_track_times(False)
            h5py.h5g.create(h5.id, path.encode(), gcpl=gcpl)


def write_artifact(
    path: str | os.PathLike,
    *,
    stage: str,
    params: Mapping[str, Any],
    data: Mapping[str, Data],
    attrs: Mapping[str, Any] | None = None,
    code_sha256: str | None = None,
) -> Path:
    """Write an artifact atomically and deterministically.

    Parameters
    ----------
    path : path-like
        Destination file (``.h5``).  Its folder is created if needed.
    stage : str
        Name of the stage (the Snakemake rule) that produced it.
    params : mapping
        The parameters that made it; stored as canonical JSON with their sha256.
    data : mapping of str to Data
        Datasets; keys may contain ``/`` to place datasets in groups.
    attrs : mapping, optional
        Extra scalar or string attributes at the root (for example a status flag).
    code_sha256 : str, optional
        Hash of the library code that produced the artifact.

    Returns
    -------
    pathlib.Path
        The final path.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    # a killed earlier writer of this same target may have left its temporary behind; one job
    # writes a given output at a time (Snakemake's guarantee), so these are stale
    for stale in path.parent.glob(f".{path.name}.*.tmp"):
        stale.unlink(missing_ok=True)
    fd, tmp_name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        fcpl = h5py.h5p.create(h5py.h5p.FILE_CREATE)
        fcpl.set_obj_track_times(False)
        fid = h5py.h5f.create(str(tmp).encode(), h5py.h5f.ACC_TRUNC, fcpl=fcpl)
        with h5py.File(fid) as h5:
            h5.attrs["stage"] = stage
            h5.attrs["camless_version"] = __version__
            h5.attrs["params_json"] = canonical_json(params)
            h5.attrs["params_sha256"] = params_sha256(params)
            if code_sha256 is not None:
                h5.attrs["code_sha256"] = code_sha256
            for key, value in (attrs or {}).items():
                h5.attrs[key] = _to_jsonable(value) if not isinstance(value, np.ndarray) else value
            for name in sorted(data):
                item = data[name]
                if not isinstance(item, Data):
                    raise TypeError(f"dataset {name!r} must be camless.artifacts.Data, "
                                    f"got {type(item).__name__}")
                _ensure_groups(h5, name)
                _write_dataset(h5, name, item)
        _publish(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return path


@dataclass(frozen=True)
class Artifact:
    """An artifact read into memory.

    Attributes
    ----------
    path : Path
    stage : str
    params : dict
        The parameters that produced it.
    attrs : dict
        All root attributes (including provenance).
    data : dict of str to numpy.ndarray
        Every dataset, keyed by its full path without the leading ``/``.
    units : dict of str to str
        The ``units`` attribute of every dataset.
    """

    path: Path
    stage: str
    params: dict
    attrs: dict
    data: dict = field(repr=False)
    units: dict = field(repr=False)

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.data[name]
        except KeyError:
            raise ArtifactError(f"{self.path}: no dataset {name!r} "
                                f"(has: {', '.join(sorted(self.data))})") from None


def _decode(value: Any) -> Any:
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.ndarray) and value.dtype.kind == "O":
        return np.array([v.decode() if isinstance(v, bytes) else v for v in value.ravel()],
                        dtype=object).reshape(value.shape)
    if isinstance(value, np.generic):
        return value.item()
    return value


_PROVENANCE = ("stage", "camless_version", "params_json", "params_sha256")


def _load(path: Path) -> tuple[dict, dict, dict]:
    """Attributes, data and units of every dataset, each dataset's checksum verified."""
    if not path.is_file():
        raise ArtifactError(f"{path}: artifact does not exist; {rebuild_hint(path)}")
    try:
        with open(path, "rb") as fh:
            signature = fh.read(8)
    except OSError as exc:
        raise ArtifactError(f"{path}: cannot be read ({exc})") from exc
    if signature != b"\x89HDF\r\n\x1a\n":
        raise ArtifactError(f"{path}: not an HDF5 file (bad signature {signature!r}); "
                            f"{rebuild_hint(path)}")
    data: dict[str, Any] = {}
    units: dict[str, str] = {}
    current = ""
    try:
        with h5py.File(path, "r") as h5:
            attrs = {k: _decode(v) for k, v in h5.attrs.items()}
            for key in _PROVENANCE:
                if key not in attrs:
                    raise ArtifactError(f"{path}: missing provenance attribute {key!r}; "
                                        "not written by camless.artifacts.write_artifact")
            names: list[str] = []
            h5.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
            for name in names:
                current = name
                obj = h5[name]
                if h5py.check_string_dtype(obj.dtype) is not None:
                    values = np.asarray(obj.asstr()[()], dtype=object)
                else:
                    values = obj[()]
                stored = _decode(obj.attrs.get("sha256", ""))
                if not stored:
                    raise ArtifactError(
                        f"{path}: dataset {name!r} has no sha256 checksum (written by an older "
                        f"camless, or not by camless.artifacts); {rebuild_hint(path)}")
                if dataset_sha256(values) != stored:
                    raise ArtifactError(
                        f"{path}: dataset {name!r} is corrupt (its values do not match the "
                        f"sha256 stored when it was written); {rebuild_hint(path)}")
                data[name] = values
                units[name] = _decode(obj.attrs.get("units", ""))
    except (OSError, RuntimeError, KeyError, ValueError, UnicodeDecodeError) as exc:
        if isinstance(exc, ArtifactError):
            raise
        where = f" (at dataset {current!r})" if current else ""
        raise ArtifactError(f"{path}: truncated or corrupt HDF5 file{where} ({exc}); "
                            f"{rebuild_hint(path)}") from exc
    return attrs, data, units


def verify_artifact(path: str | os.PathLike) -> None:
    """Check that ``path`` is a whole camless artifact whose every dataset matches its checksum.

    Raises
    ------
    ArtifactError
        Naming the file, the dataset at fault and the command that rebuilds it.
    """
    _load(Path(path))


def read_artifact(
    path: str | os.PathLike,
    *,
    stage: str | Iterable[str] | None = None,
    require: Iterable[str] = (),
) -> Artifact:
    """Open an artifact read-only, check it, and load it.

    Parameters
    ----------
    path : path-like
    stage : str or iterable of str, optional
        The stage(s) that may have produced it; anything else is an error.
    require : iterable of str
        Datasets that must be present.

    Raises
    ------
    ArtifactError
        Naming the file and what is wrong: missing, not HDF5, truncated or corrupt (a dataset
        whose values do not match its stored sha256 is named), no provenance, wrong stage, or
        a required dataset missing; for a damaged file, with the command that rebuilds it.
    """
    path = Path(path)
    attrs, data, units = _load(path)
    if stage is not None:
        allowed = {stage} if isinstance(stage, str) else set(stage)
        if attrs["stage"] not in allowed:
            raise ArtifactError(f"{path}: written by stage {attrs['stage']!r}, "
                                f"expected {' or '.join(sorted(allowed))}")
    missing = [name for name in require if name not in data]
    if missing:
        raise ArtifactError(f"{path}: missing dataset(s) {', '.join(missing)} "
                            f"(stage {attrs['stage']!r} has: {', '.join(sorted(data))})")
    params = json.loads(attrs["params_json"])
    return Artifact(path=path, stage=attrs["stage"], params=params, attrs=attrs,
                    data=data, units=units)
