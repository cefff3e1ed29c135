"""Bring-your-own IR frames: an HDF5 stack or image files with a CSV manifest (README).

HDF5 (``.h5``): datasets ``frames`` (n, H, W; uint8, uint16, float32 or float64),
``crank_angle_cad`` (n,), ``cycle`` (n,), ``window_mask`` and ``exclusion_mask`` (H, W; nonzero =
inside the window / excluded), optionally ``background`` (m, H, W; gas-free frames, e.g. motored
cycles) with ``background_crank_angle_cad`` (m,).

CSV manifest (``.csv``): ``#`` comment lines, then a header ``file,crank_angle_cad,cycle`` and one
row per frame; ``file`` is an image OpenCV reads (PNG, TIFF, ...; single channel, read unchanged),
relative to the manifest.  The window and exclusion masks are image files named in config.

Everything is validated before anything is written: each problem raises :class:`FrameError`
naming the file and the frame.
"""

from __future__ import annotations

import csv
import os
from pathlib import Path

import numpy as np

from camless.imaging.render import FrameSet

__all__ = ["FrameError", "load_user_frames", "validate_frames"]

ALLOWED_DTYPES = (np.uint8, np.uint16, np.float32, np.float64)


class FrameError(ValueError):
    """User frames that cannot be processed; the message names the file and the frame."""


def validate_frames(frames, theta_cad, cycle, window, exclusion, source: str,
                    names: list[str] | None = None) -> None:
    """Check a stack of frames and its metadata; raise :class:`FrameError` on the first problem.

    ``names[k]`` says where frame k came from (default ``source: frame k``).
    """
    def where(k):
        return names[k] if names else f"{source}: frame {k}"

    frames = np.asarray(frames)
    if frames.ndim != 3:
        raise FrameError(f"{source}: frames must be a stack (n, height, width), got shape "
                         f"{frames.shape}")
    if frames.dtype not in ALLOWED_DTYPES:
        raise FrameError(f"{source}: frames must be uint8, uint16, float32 or float64, got "
                         f"{frames.dtype}")
    n = frames.shape[0]
    if n == 0:
        raise FrameError(f"{source}: no frames")
    theta = np.asarray(theta_cad, dtype=float)
    cyc = np.asarray(cycle, dtype=float)
    if theta.shape != (n,):
        raise FrameError(f"{source}: {theta.size} crank angles for {n} frames")
    if cyc.shape != (n,):
        raise FrameError(f"{source}: {cyc.size} cycle numbers for {n} frames")
    for k in range(n):
        if not np.isfinite(theta[k]):
            raise FrameError(f"{where(k)}: crank angle missing or not a number")
        if not np.isfinite(cyc[k]):
            raise FrameError(f"{where(k)}: cycle number missing or not a number")
        f = frames[k]
        if frames.dtype.kind == "f" and not np.all(np.isfinite(f)):
            raise FrameError(f"{where(k)}: {int(np.count_nonzero(~np.isfinite(f)))} pixels are "
                             f"NaN or infinite")
        if f.min() == f.max():
            raise FrameError(f"{where(k)}: constant frame (every pixel {f.flat[0]})")
    for name, mask in (("window_mask", window), ("exclusion_mask", exclusion)):
        m = np.asarray(mask)
        if m.shape != frames.shape[1:]:
            raise FrameError(f"{source}: {name} has shape {m.shape}, the frames "
                             f"{frames.shape[1:]}")
    w = np.asarray(window).astype(bool)
    e = np.asarray(exclusion).astype(bool)
    if not (w & ~e).any():
        raise FrameError(f"{source}: no pixel inside the window outside the exclusion mask")
    if w.all():
        raise FrameError(f"{source}: the window mask covers the whole frame; the piston pixels "
                         f"outside it are needed for N(theta)")


def _read_image(path: Path, where: str) -> np.ndarray:
    import cv2

    if not path.is_file():
        raise FrameError(f"{where}: image file {path} does not exist")
    img = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if img is None:
        raise FrameError(f"{where}: OpenCV cannot read {path}")
    if img.ndim != 2:
        raise FrameError(f"{where}: {path} has {img.shape[2]} channels; single-channel "
                         f"(grey) images are required")
    return img


def _load_h5(path: Path) -> FrameSet:
    import h5py

    try:
        h5 = h5py.File(path, "r")
    except OSError as exc:
        raise FrameError(f"{path}: not a readable HDF5 file ({exc})") from None
    with h5:
        for key in ("frames", "crank_angle_cad", "cycle", "window_mask", "exclusion_mask"):
            if key not in h5:
                raise FrameError(f"{path}: dataset {key!r} missing (has: "
                                 f"{', '.join(sorted(h5))})")
        frames = h5["frames"][()]
        theta, cyc = h5["crank_angle_cad"][()], h5["cycle"][()]
        win, exc = h5["window_mask"][()], h5["exclusion_mask"][()]
        if "background" in h5:
            bg = h5["background"][()]
            if "background_crank_angle_cad" not in h5:
                raise FrameError(f"{path}: 'background' needs 'background_crank_angle_cad'")
            bg_theta = h5["background_crank_angle_cad"][()]
        else:
            bg, bg_theta = np.zeros((0,) + frames.shape[1:], frames.dtype), np.zeros(0)
    validate_frames(frames, theta, cyc, win, exc, str(path))
    if bg.shape[0]:
        validate_frames(bg, bg_theta, np.zeros(bg.shape[0]), win, exc, f"{path} (background)")
    return FrameSet(frames, np.asarray(theta, float), np.asarray(cyc).astype(np.int64),
                    np.asarray(win).astype(bool), np.asarray(exc).astype(bool) &
                    np.asarray(win).astype(bool), bg, np.asarray(bg_theta, float))


def _load_manifest(path: Path, window_mask: str, exclusion_mask: str) -> FrameSet:
    try:
        lines = [ln for ln in path.read_text().splitlines() if ln.strip()
                 and not ln.lstrip().startswith("#")]
    except OSError as exc:
        raise FrameError(f"{path}: cannot read manifest ({exc})") from None
    rows = list(csv.DictReader(lines))
    need = {"file", "crank_angle_cad", "cycle"}
    if not rows or not need <= set(rows[0]):
        raise FrameError(f"{path}: manifest needs a header with columns "
                         f"{', '.join(sorted(need))} and at least one row")
    base = path.parent
    frames, theta, cyc, names = [], [], [], []
    for k, row in enumerate(rows):
        where = f"{path}: frame {k} ({row['file']})"
        names.append(where)
        img = _read_image(base / row["file"], where)
        if frames and img.shape != frames[0].shape:
            raise FrameError(f"{where}: shape {img.shape} differs from the first frame's "
                             f"{frames[0].shape}")
        if frames and img.dtype != frames[0].dtype:
            raise FrameError(f"{where}: dtype {img.dtype} differs from the first frame's "
                             f"{frames[0].dtype}")
        frames.append(img)
        for col, out in (("crank_angle_cad", theta), ("cycle", cyc)):
            try:
                out.append(float(row[col]))
            except (TypeError, ValueError):
                out.append(np.nan)
    if not window_mask or not exclusion_mask:
        raise FrameError(f"{path}: a CSV manifest needs imaging.user.window_mask and "
                         f"imaging.user.exclusion_mask (mask images)")
    win = _read_image(Path(window_mask), f"{window_mask} (window mask)") != 0
    exc = _read_image(Path(exclusion_mask), f"{exclusion_mask} (exclusion mask)") != 0
    stack = np.stack(frames)
    validate_frames(stack, theta, cyc, win, exc, str(path), names)
    empty = np.zeros((0,) + stack.shape[1:], stack.dtype)
    return FrameSet(stack, np.asarray(theta), np.asarray(cyc).astype(np.int64), win, exc & win,
                    empty, np.zeros(0))


def load_user_frames(path: str | os.PathLike, window_mask: str = "",
                     exclusion_mask: str = "") -> FrameSet:
    """Read and validate user frames (HDF5 stack or CSV manifest of image files)."""
    path = Path(path)
    if not path.is_file():
        raise FrameError(f"{path}: user frames file does not exist (config imaging.user.path)")
    if path.suffix == ".h5":
        return _load_h5(path)
    if path.suffix == ".csv":
        return _load_manifest(path, window_mask, exclusion_mask)
    raise FrameError(f"{path}: user frames must be an .h5 stack or a .csv manifest")
