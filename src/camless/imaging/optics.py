"""View geometry of the optical engine (Table 2.1, Fig. 2.7, Fig. 2.9).

The IR camera looks up through the window in the Bowditch piston (diameter d_win of Table 2.1)
at the cylinder head: the intake valves (the larger arcs, top of the image), the exhaust valves
(the smaller arcs, bottom) and the spark plug in the middle.  Outside the window it sees the
piston crown.  Image coordinates: x to the right, y up (towards the intake side), origin at the
bore axis, in mm.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["ViewGeometry", "ambient_transmissivity"]


@dataclass(frozen=True)
class ViewGeometry:
    """Pixel grid and the parts of the head seen through the window.

    Attributes
    ----------
    width_px, height_px : int
    pixel_mm : float
        Size of one pixel projected on the head [mm].
    bore_mm, window_diameter_mm : float
        Table 2.1: B = 86 mm, d_win = 58 mm.
    intake_diameter_mm, exhaust_diameter_mm : float
        Table 2.1: 34 and 30 mm.
    intake_centers_mm, exhaust_centers_mm : tuple of (x, y)
        Valve centres [mm].
    spark_center_mm : (x, y)
    spark_radius_mm : float
        Radius of the hot spark-plug body seen from below [mm].
    exclusion_radius_mm : float
        Pixels within this radius of the spark plug are excluded from segmentation (sec. 2.3.2).
    """

    width_px: int
    height_px: int
    pixel_mm: float
    bore_mm: float
    window_diameter_mm: float
    intake_diameter_mm: float
    exhaust_diameter_mm: float
    intake_centers_mm: tuple
    exhaust_centers_mm: tuple
    spark_center_mm: tuple
    spark_radius_mm: float
    exclusion_radius_mm: float

    def __post_init__(self) -> None:
        if self.window_diameter_mm >= self.bore_mm:
            raise ValueError("the window must be smaller than the bore")
        if self.window_diameter_mm / self.pixel_mm > min(self.width_px, self.height_px):
            raise ValueError(f"the {self.window_diameter_mm} mm window does not fit into "
                             f"{self.width_px} x {self.height_px} pixels of {self.pixel_mm} mm")

    def coordinates(self) -> tuple[np.ndarray, np.ndarray]:
        """x, y [mm] of every pixel centre, shape (height, width)."""
        j = (np.arange(self.width_px) - (self.width_px - 1) / 2.0) * self.pixel_mm
        i = ((self.height_px - 1) / 2.0 - np.arange(self.height_px)) * self.pixel_mm
        return np.meshgrid(j, i)

    def window_mask(self) -> np.ndarray:
        """Pixels inside the optical window (bool, (H, W))."""
        x, y = self.coordinates()
        return np.hypot(x, y) <= self.window_diameter_mm / 2.0

    def exclusion_mask(self) -> np.ndarray:
        """Pixels around the spark plug, excluded from segmentation (bool, (H, W))."""
        x, y = self.coordinates()
        sx, sy = self.spark_center_mm
        return np.hypot(x - sx, y - sy) <= self.exclusion_radius_mm

    def part_map(self) -> np.ndarray:
        """What the camera sees behind the gas: 0 piston (outside the window), 1 head,
        2 intake valve, 3 exhaust valve, 4 spark plug (int8, (H, W))."""
        x, y = self.coordinates()
        part = np.where(self.window_mask(), 1, 0).astype(np.int8)
        inside = part == 1
        for (cx, cy) in self.intake_centers_mm:
            part[inside & (np.hypot(x - cx, y - cy) <= self.intake_diameter_mm / 2)] = 2
        for (cx, cy) in self.exhaust_centers_mm:
            part[inside & (np.hypot(x - cx, y - cy) <= self.exhaust_diameter_mm / 2)] = 3
        sx, sy = self.spark_center_mm
        part[inside & (np.hypot(x - sx, y - sy) <= self.spark_radius_mm)] = 4
        return part


def ambient_transmissivity(piston_position_m, gap_mm: float, attenuation_length_mm: float):
    """tau_amb(theta) of the air path between piston window and mirror (Fig. 2.9).

    Chosen Beer-Lambert form tau = exp(-(gap + s(theta)) / L): the path grows with the piston
    position s(theta) of (2.1), so the transmittance falls as the piston moves down, as sec. 2.3.2
    describes.
    """
    s_mm = np.asarray(piston_position_m, dtype=float) * 1e3
    return np.exp(-(gap_mm + s_mm) / attenuation_length_mm)
