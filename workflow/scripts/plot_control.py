"""Figures of chapter 4 (Figs. 4.2-4.9) and the strand's own figures (designs, predicted error
spectrum, order sweep).  ``snakemake.params.figure`` names the figure; data come from artifacts."""

import numpy as np

from camless.artifacts import read_artifact
from camless.control.cases import reference, stft_times
from camless.plots import control as plots
from camless.plots import save_figure
from camless.runlog import stage_log
from camless.spectral import gaussian_window

with stage_log(snakemake.log[0], snakemake.rule) as log:
    which = snakemake.params.figure
    science = dict(snakemake.params.science)
    inp = snakemake.input

    def run(path):
        art = read_artifact(path, stage="control_run", require=["t", "r", "low/e", "high/e"])
        sides = {lab: {k: art[f"{lab}/{k}"] for k in ("e", "u", "dft_u", "dft_e", "stft_u",
                                                          "stft_e")} for lab in ("low", "high")}
        return art, sides

    if which == "4.2":
        ref = reference(science, "nonstationary")
        t = np.arange(0.0, ref.duration_s, 1e-3)
        times = stft_times(science)
        c = float(times[len(times) // 2])
        fig = plots.fig_4_2_stft_illustration(t, ref.value(t) - ref.offset_m,
                                              gaussian_window(t - c,
                                                              science["spectra"]["stft_width_s"]),
                                              c)
    elif which == "4.3":
        low = read_artifact(inp.low, stage="control_designs", require=["bode/f", "bode/C"])
        rc = read_artifact(inp.rc, stage="control_designs", require=["bode/f", "bode/C"])
        fig = plots.fig_4_3_bode(low["bode/f"], low["bode/C"], rc["bode/C"])
    elif which in ("4.4", "4.5"):
        art, s = run(inp.run)
        t = art["t"]
        fig = plots.fig_4_4_stationary(t, art["r"], s["low"], s["high"], art["dft_f"],
                                       art["dft_r"],
                                       (t[-1] - 0.3, t[-1]),
                                       f"{art.attrs['plant']} plant, stationary 10 Hz")
    elif which in ("4.6", "4.8"):
        art, s = run(inp.run)
        t = art["t"]
        after = float(art.attrs["evaluate_after_s"])
        fig = plots.fig_4_6_nonstationary(t, art["r"], s["low"], s["high"], art["dft_f"],
                                          art["dft_r"],
                                          [(after, after + 0.4), (t[-1] - 0.25, t[-1])],
                                          f"{art.attrs['plant']} plant, 5 -> 20 Hz")
    elif which in ("4.7", "4.9"):
        art, s = run(inp.run)
        tt = art["stft_t"]
        fref = np.interp(tt, art["t"], art["frequency"])
        fig = plots.fig_4_7_stft(tt, art["stft_f"], s["low"], s["high"], fref)
    elif which == "designs":
        names, evs, F1 = [], [], []
        f = None
        for p in inp.designs:
            a = read_artifact(p, stage="control_designs", require=["analysis/F1"])
            gm, pm = a["analysis/gain_margin_db"], a["analysis/phase_margin_deg"]
            pk = a["analysis/peak_f1"]
            names.append(f"{a.attrs['design']}: GM >= {np.min(np.abs(gm)):.1f} dB, "
                         f"PM >= {np.min(pm):.0f} deg, max|F1| <= {np.max(pk):.2f}")
            evs.append(a["analysis/eigenvalues"][0] if "analysis/eigenvalues" in a.data else None)
            F1.append(a["analysis/F1"][0])
            f = a["analysis/f"]
        fig = plots.designs_figure(names, evs, f, F1)
    elif which == "error_gfrf":
        a = read_artifact(inp.error_gfrf, stage="control_error_gfrf",
                          require=["harmonic", "low/predicted", "low/simulated"])
        fig = plots.error_spectrum_figure(a["harmonic"], a["low/predicted"], a["low/simulated"],
                                          a["high/predicted"], a["high/simulated"],
                                          a["low/simulated_plant"], a["high/simulated_plant"],
                                          f"{a.attrs['plant_orifice']}-orifice plant")
    elif which == "order_sweep":
        a = read_artifact(inp.sweep, stage="control_order_sweep", require=["N"])
        fig = plots.order_sweep_figure(a["N"], a["stationary/reduction_max"],
                                       a["nonstationary/reduction_max"], 87.0, 79.0)
    else:
        raise ValueError(f"unknown figure {which!r}")
    save_figure(fig, snakemake.output[0])
    log.info("wrote %s", snakemake.output[0])
