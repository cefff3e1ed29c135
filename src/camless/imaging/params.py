"""Imaging settings from the ``imaging:`` config section and Table 2.1."""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from camless.imaging.chain import CalibrationParams
from camless.imaging.optics import ViewGeometry
from camless.imaging.planck import Band
from camless.imaging.render import CameraParams, SceneParams
from camless.imaging.segmentation import SegmentationParams

__all__ = ["calibration_from_config", "camera_from_config", "scene_from_config",
           "segmentation_from_config", "view_from_config"]


def view_from_config(syn: Mapping[str, Any], table_path: str | os.PathLike) -> ViewGeometry:
    """View geometry: bore, window and valve diameters from Table 2.1, layout from config."""
    from camless.engine.table import load_table_2_1

    t = load_table_2_1(Path(table_path))
    lay = syn["layout"]
    return ViewGeometry(
        width_px=int(syn["width_px"]), height_px=int(syn["height_px"]),
        pixel_mm=float(syn["pixel_mm"]), bore_mm=t["B"] * 1e3,
        window_diameter_mm=t["d_win"] * 1e3, intake_diameter_mm=t["D_iv"] * 1e3,
        exhaust_diameter_mm=t["D_ev"] * 1e3,
        intake_centers_mm=tuple(tuple(map(float, c)) for c in lay["intake_centers_mm"]),
        exhaust_centers_mm=tuple(tuple(map(float, c)) for c in lay["exhaust_centers_mm"]),
        spark_center_mm=tuple(map(float, lay["spark_center_mm"])),
        spark_radius_mm=float(lay["spark_radius_mm"]),
        exclusion_radius_mm=float(lay["exclusion_radius_mm"]))


def scene_from_config(scene: Mapping[str, Any]) -> SceneParams:
    return SceneParams(**{k: float(v) for k, v in scene.items()})


def camera_from_config(cam: Mapping[str, Any]) -> CameraParams:
    lo, hi = (float(x) for x in cam["band_um"])
    rest = {k: v for k, v in cam.items() if k not in ("band_um", "detector")}
    rest = {k: (int(v) if k == "bits" else float(v)) for k, v in rest.items()}
    return CameraParams(band=Band(lo, hi, str(cam["detector"])), **rest)


def segmentation_from_config(proc: Mapping[str, Any]) -> SegmentationParams:
    return SegmentationParams(median_px=int(proc["median_px"]), beta=float(proc["beta"]),
                              max_iterations=int(proc["max_iterations"]),
                              mixed_max_ratio=float(proc["mixed_max_ratio"]),
                              mixed_min_fraction=float(proc["mixed_min_fraction"]),
                              piston_margin_px=int(proc["piston_margin_px"]))


def calibration_from_config(cal: Mapping[str, Any]) -> CalibrationParams:
    a3 = cal["A3"]
    return CalibrationParams(
        soot_emissivity=float(cal["soot_emissivity"]),
        soot_emissivity_range=tuple(float(x) for x in cal["soot_emissivity_range"]),
        A3=None if a3 is None else float(a3), T_piston_K=float(cal["T_piston_K"]),
        eta_step=float(cal["eta_step"]), front_band_px=int(cal["front_band_px"]),
        level_radius_px=int(cal["level_radius_px"]), min_frames=int(cal["min_frames"]),
        interval_sigma=float(cal["interval_sigma"]),
        trusted_route=str(cal["trusted_route"]))
