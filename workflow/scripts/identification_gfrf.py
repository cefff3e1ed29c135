"""GFRFs (3.50)/(3.51) of the identified Wiener and Hammerstein models, Fig. 3.5 axes -> gfrf.h5.

H1 on the spectra's frequency line, H2 on the square grid and the H3 slice at f3, per structure,
stored in the units of Fig. 3.5 (H2 in 1/mm, H3 in 1/mm^2) for Figs. 3.10/3.11.
"""

import numpy as np

from camless.artifacts import Data, write_artifact
from camless.identification.block_models import STRUCTURES, gfrf_grids
from camless.identification.model_io import read_identified
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    sp, g = science["spectra"], science["gfrf"]
    f = np.linspace(sp["f_min_Hz"], sp["f_max_Hz"], sp["n_frequencies"])
    grid = np.linspace(-g["grid_f_max_Hz"], g["grid_f_max_Hz"], g["n_grid"])
    models = read_identified(snakemake.input.identified)
    data = {
        "f": Data(f, "Hz", "input frequency grid of H1"),
        "grid_f": Data(grid, "Hz", "axis of the H2 / H3 grids (both arguments)"),
    }
    for s in STRUCTURES:
        gr = gfrf_grids(models[s], f, grid, g["h3_f3_Hz"])
        log.info("%s: |H1| peak %.4g at %.1f Hz; H2 %d x %d, H3 slice at f3 = %g Hz", s,
                 np.abs(gr.H1).max(), f[np.argmax(np.abs(gr.H1))], grid.size, grid.size,
                 gr.f3_hz)
        # SI m^(1-n) -> the units of Fig. 3.5
        data[f"{s}/H1"] = Data(gr.H1, "m/m", f"H1(j 2 pi f), eq. (3.50)/(3.51), {s}")
        data[f"{s}/H2"] = Data(gr.H2 * 1e-3, "1/mm", "H2(j 2 pi f1, j 2 pi f2) "
                               f"[f1 index, f2 index], eq. (3.50)/(3.51), {s}")
        data[f"{s}/H3_slice"] = Data(gr.H3_slice * 1e-6, "1/mm^2", "H3(j 2 pi f1, j 2 pi f2, "
                                     f"j 2 pi h3_f3_Hz), eq. (3.50)/(3.51), {s}")
    write_artifact(snakemake.output[0], stage=snakemake.rule, params=science,
                   code_sha256=snakemake.params.code, data=data,
                   attrs={"h3_f3_Hz": g["h3_f3_Hz"], "structures": list(STRUCTURES)})
