"""Taylor coefficients (3.37), GFRFs H1, H2 grid, H3 slice (3.44)-(3.47) -> volterra_gfrf.h5.

The fast GFRFs (harmonic probing) are checked against the literal Carleman formula on random
frequency tuples and H1 against the foundation's linear H1; both checks are stored.
"""

import numpy as np

from camless.actuator.linear import frequency_response, linearize
from camless.artifacts import Data, write_artifact
from camless.runlog import stage_log
from camless.volterra.carleman import carleman
from camless.volterra.gfrf import antidiagonal, gfrf, gfrf_carleman, ridge_summary
from camless.volterra.plant import actuator_from_config
from camless.volterra.taylor import polynomial_system

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    vol = science["volterra"]
    model = actuator_from_config(snakemake.input.table, science["inner_loop"],
                                 vol["k_tanh_per_m"])
    N = vol["order"]
    poly = polynomial_system(model, N)
    log.info("Taylor coefficients A_1..A_%d of the scaled field; radius: x_s < %.4g mm, "
             "|p_c - p_ceq| < %.4g MPa", N, poly.radius["x_s"] * 1e3, poly.radius["p_c"] / 1e6)
    sp, g = vol["spectra"], vol["gfrf"]
    f = np.linspace(sp["f_min_Hz"], sp["f_max_Hz"], sp["n_frequencies"])
    h1 = gfrf(poly, f[:, None])
    h1_lin = frequency_response(linearize(model.params, model.loop), f)
    h1_err = float(np.max(np.abs(h1 - h1_lin) / np.abs(h1_lin)))
    log.info("H1 vs foundation linear H1: max relative difference %.2e", h1_err)
    grid = np.linspace(-g["grid_f_max_Hz"], g["grid_f_max_Hz"], g["n_grid"])
    F1, F2 = np.meshgrid(grid, grid, indexing="ij")
    h2 = gfrf(poly, np.stack([F1, F2], axis=-1))
    h3 = gfrf(poly, np.stack([F1, F2, np.full_like(F1, g["h3_f3_Hz"])], axis=-1))
    log.info("H2 on a %d x %d grid, H3 slice at f3 = %g Hz", grid.size, grid.size, g["h3_f3_Hz"])
    # the anti-diagonal H2(f, -f) at 0.5 Hz, beside H1 there (why |H2| peaks where it does)
    f_anti = np.arange(0.5, sp["f_max_Hz"] + 0.25, 0.5)
    h1_anti, h2_anti = antidiagonal(poly, f_anti)
    ridge = ridge_summary(f_anti, np.abs(h2_anti), 25.0)
    log.info("anti-diagonal |H2(f, -f)| peaks at %.1f Hz; at 25 Hz %.3f of it; above 0.9 of it "
             "over %.1f-%.1f Hz; |H1| peaks at %.1f Hz", ridge["f_peak"], ridge["ref_fraction"],
             ridge["f_lo"], ridge["f_hi"], f_anti[np.argmax(np.abs(h1_anti))])
    # literal Carleman reference on random tuples (seeded), orders 1..min(N, 4)
    rng = np.random.default_rng(20260101)
    n_max = min(N, 4)
    car = carleman(poly, n_max)
    check = np.full((n_max, g["n_check_tuples"]), np.nan)
    for n in range(1, n_max + 1):
        for i in range(g["n_check_tuples"]):
            t = rng.uniform(-g["grid_f_max_Hz"], g["grid_f_max_Hz"], n)
            ref = gfrf_carleman(car, t)
            check[n - 1, i] = abs(gfrf(poly, t) - ref) / abs(ref)
        log.info("literal Carleman (dim %d) vs harmonic probing, order %d: max rel %.2e",
                 car.dim, n, np.max(check[n - 1]) if check.shape[1] else np.nan)
    if check.size and not np.all(check < 1e-9):
        raise RuntimeError(f"fast and literal GFRFs disagree: max relative {np.nanmax(check):.3g}")
    data = {
        "f": Data(f, "Hz", "input frequency grid of H1"),
        "H1": Data(h1, "m/m", "H1(j 2 pi f), eq. (3.44), harmonic probing"),
        "grid_f": Data(grid, "Hz", "axis of the H2 / H3 grids (both arguments)"),
        "H2": Data(h2, "1/mm", "H2(j 2 pi f1, j 2 pi f2) [f1 index, f2 index], eq. (3.45)"),
        "H3_slice": Data(h3, "1/mm^2", "H3(j 2 pi f1, j 2 pi f2, j 2 pi h3_f3_Hz), eq. (3.46)"),
        "antidiagonal/f": Data(f_anti, "Hz", "frequencies f of the anti-diagonal (f, -f)"),
        "antidiagonal/H1": Data(h1_anti, "m/m", "H1(j 2 pi f) there"),
        "antidiagonal/H2": Data(h2_anti, "1/mm", "H2(j 2 pi f, -j 2 pi f), eq. (3.45)"),
        "check/h1_vs_linear_max_rel": Data(h1_err, "1", "max |H1 - foundation H1| / |H1|"),
        "check/literal_vs_fast_rel": Data(check, "1", "relative difference, literal Carleman "
                                          "(3.47) vs harmonic probing [order - 1, tuple]"),
        "taylor/state_scale": Data(np.array(poly.scaling.state), "SI",
                                   "scaled state z = x / state_scale (m, m/s, Pa, m, m/s)"),
        "taylor/B": Data(poly.B, "scaled", "B_0 of (3.37), scaled"),
        "taylor/C": Data(poly.C, "scaled", "C_1 of (3.38), scaled"),
    }
    for k, Ak in enumerate(poly.A, start=1):
        data[f"taylor/A{k}"] = Data(Ak, "scaled", f"A_{k} of (3.37), Kronecker form (5 x 5^{k})")
    write_artifact(snakemake.output[0], stage=snakemake.rule, params=science,
                   code_sha256=snakemake.params.code, data=data,
                   attrs={"h3_f3_Hz": g["h3_f3_Hz"], "order": N, "carleman_dim": car.dim,
                          "radius_x_s_m": poly.radius["x_s"], "radius_p_c_Pa": poly.radius["p_c"]})
