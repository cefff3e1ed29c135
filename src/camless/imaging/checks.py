"""Cross-field configuration checks of the imaging section (run at Snakefile parse time).

Standard library only: it is imported while the Snakefile is parsed.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

from camless.engine.table import TableError, load_table_2_1

__all__ = ["MAX_PIXELS", "check_imaging_config"]

#: bound on frames x pixels of one synthetic run (each pixel costs ~10 bytes over frames, truth
#: and labels, more while rendering): 2e7 pixels is ~0.2-0.5 GB, 4 x the default 60 frames
MAX_PIXELS = 20_000_000


def check_imaging_config(config: Mapping[str, Any], root: str | Path = ".") -> Iterator[str]:
    """Yield one message per inconsistent setting of ``imaging`` (and its link to ``engine``)."""
    img = config.get("imaging")
    if not isinstance(img, Mapping):
        return
    root = Path(root)
    if img.get("source") == "user":
        user = img.get("user", {})
        path = str(user.get("path", ""))
        if not path:
            yield "key 'imaging.user.path': source is 'user' but no frames file is given"
        elif not (root / path).is_file():
            yield f"key 'imaging.user.path': {path} does not exist"
        elif path.endswith(".csv"):
            for key in ("window_mask", "exclusion_mask"):
                p = str(user.get(key, ""))
                if not p:
                    yield f"key 'imaging.user.{key}': a CSV manifest needs a mask image"
                elif not (root / p).is_file():
                    yield f"key 'imaging.user.{key}': {p} does not exist"
    syn = img.get("synthetic", {})
    try:
        n_px = (len(syn["angles_cad"]) * (int(syn["n_cycles"]) + int(syn["n_background_cycles"]))
                * int(syn["width_px"]) * int(syn["height_px"]))
        if n_px > MAX_PIXELS:
            yield (f"keys 'imaging.synthetic.{{angles_cad, n_cycles, n_background_cycles, "
                   f"width_px, height_px}}': {n_px} pixels in all, more than {MAX_PIXELS}")
        scene = syn["scene"]
        if not float(scene["eps_sparse"]) < float(scene["eps_dense"]):
            yield ("keys 'imaging.synthetic.scene.eps_sparse/eps_dense': sparse soot must have "
                   "the smaller emissivity")
        lay = syn["layout"]
        if float(lay["exclusion_radius_mm"]) < float(lay["spark_radius_mm"]):
            yield ("keys 'imaging.synthetic.layout.exclusion_radius_mm/spark_radius_mm': the "
                   "excluded disc must cover the spark plug")
        lo, hi = (float(x) for x in syn["camera"]["band_um"])
        if not lo < hi:
            yield f"key 'imaging.synthetic.camera.band_um': [{lo}, {hi}] is not increasing"
    except (KeyError, TypeError, ValueError):
        return  # the schema reports missing or mistyped keys
    eng = config.get("engine", {})
    if img.get("source") == "synthetic":
        etas = [float(e) for e in eng.get("eta_sweep", {}).get("etas", [])]
        eta = float(syn["true_eta"])
        if etas and not min(etas) <= eta <= max(etas):
            yield (f"key 'imaging.synthetic.true_eta': {eta} lies outside the eta sweep "
                   f"engine.eta_sweep.etas [{min(etas)}, {max(etas)}]; the calibration cannot "
                   f"recover it")
        try:
            table = load_table_2_1(root / str(eng.get("table", "")))
        except (TableError, OSError):
            return  # the engine checks report the table
        if "d_win" in table:
            win_px = table["d_win"] * 1e3 / float(syn["pixel_mm"])
            if win_px > min(int(syn["width_px"]), int(syn["height_px"])):
                yield (f"keys 'imaging.synthetic.{{pixel_mm, width_px, height_px}}': the "
                       f"{table['d_win'] * 1e3:g} mm window (Table 2.1) spans {win_px:.0f} px, "
                       f"more than the frame")
