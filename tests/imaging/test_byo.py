"""Bring-your-own frames: each bad input stops with one error naming the file and the frame."""

import cv2
import h5py
import numpy as np
import pytest

from camless.imaging.byo import FrameError, load_user_frames


def _stack(n=4, h=40, w=50):
    rng = np.random.default_rng(0)
    frames = rng.integers(100, 2000, (n, h, w)).astype(np.uint16)
    yy, xx = np.mgrid[:h, :w]
    win = np.hypot(yy - h / 2, xx - w / 2) < 15
    exc = np.hypot(yy - h / 2, xx - w / 2) < 3
    return frames, np.array([30.0, 30.0, 40.0, 40.0][:n]), np.array([0, 1, 0, 1][:n]), win, exc


def _write_h5(path, frames, theta, cycle, win, exc):
    with h5py.File(path, "w") as h5:
        h5["frames"], h5["crank_angle_cad"], h5["cycle"] = frames, theta, cycle
        h5["window_mask"], h5["exclusion_mask"] = win.astype(np.uint8), exc.astype(np.uint8)


def test_good_h5(tmp_path):
    p = tmp_path / "frames.h5"
    _write_h5(p, *_stack())
    fs = load_user_frames(p)
    assert fs.frames.shape == (4, 40, 50) and fs.window_mask.dtype == bool
    assert fs.background.shape[0] == 0


@pytest.mark.parametrize("problem, match", [
    ("nan", "frame 2: .* NaN"),
    ("constant", "frame 1: constant frame"),
    ("shape", "frames must be a stack"),
    ("dtype", "must be uint8, uint16, float32 or float64"),
    ("angle", "frame 3: crank angle missing"),
    ("mask", "window_mask has shape"),
])
def test_bad_h5(tmp_path, problem, match):
    frames, theta, cycle, win, exc = _stack()
    if problem == "nan":
        frames = frames.astype(np.float32)
        frames[2, 5, 5] = np.nan
    elif problem == "constant":
        frames[1] = 7
    elif problem == "shape":
        frames = frames[0]
    elif problem == "dtype":
        frames = frames.astype(np.int32)
    elif problem == "angle":
        theta = theta.copy()
        theta[3] = np.nan
    elif problem == "mask":
        win = win[:, :-1]
    p = tmp_path / "frames.h5"
    _write_h5(p, frames, theta, cycle, win, exc)
    with pytest.raises(FrameError, match=match) as err:
        load_user_frames(p)
    assert str(p) in str(err.value)


def test_csv_manifest(tmp_path):
    frames, theta, cycle, win, exc = _stack()
    rows = ["# my engine", "file,crank_angle_cad,cycle"]
    for k, f in enumerate(frames):
        cv2.imwrite(str(tmp_path / f"f{k}.png"), f)
        rows.append(f"f{k}.png,{theta[k]},{cycle[k]}")
    cv2.imwrite(str(tmp_path / "win.png"), win.astype(np.uint8) * 255)
    cv2.imwrite(str(tmp_path / "exc.png"), exc.astype(np.uint8) * 255)
    (tmp_path / "m.csv").write_text("\n".join(rows) + "\n")
    fs = load_user_frames(tmp_path / "m.csv", str(tmp_path / "win.png"), str(tmp_path / "exc.png"))
    assert np.array_equal(fs.frames, frames) and np.array_equal(fs.window_mask, win)
    # a missing crank angle names the manifest, the frame and its file
    (tmp_path / "bad.csv").write_text("\n".join(rows[:3] + ["f1.png,,1"]) + "\n")
    with pytest.raises(FrameError, match=r"bad.csv: frame 1 \(f1.png\): crank angle missing"):
        load_user_frames(tmp_path / "bad.csv", str(tmp_path / "win.png"),
                         str(tmp_path / "exc.png"))
    # a frame of another shape
    cv2.imwrite(str(tmp_path / "small.png"), frames[0][:30])
    (tmp_path / "shape.csv").write_text("\n".join(rows[:3] + ["small.png,40,1"]) + "\n")
    with pytest.raises(FrameError, match=r"frame 1 \(small.png\): shape"):
        load_user_frames(tmp_path / "shape.csv", str(tmp_path / "win.png"),
                         str(tmp_path / "exc.png"))
    with pytest.raises(FrameError, match="does not exist"):
        load_user_frames(tmp_path / "none.csv")
