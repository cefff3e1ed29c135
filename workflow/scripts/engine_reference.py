"""Cantera reference engine (GT-Power stand-in, sec. 2.3.1) -> results/engine/reference.h5."""

from camless.artifacts import Data, write_artifact
from camless.engine.cantera_reference import simulate_cantera
from camless.engine.params import model_from_config
from camless.engine.solver import output_grid
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    ref = science["reference"]
    model = model_from_config(science["model"]).with_(Cd=ref["Cd"], alpha=ref["alpha"])
    theta = output_grid(model, science["model"]["output_step_cad"])
    data = {}
    for props in ("variable", "constant"):
        res = simulate_cantera(model, props, theta, rtol=ref["rtol"], atol=ref["atol"])
        log.info("%s properties: p %.4g..%.4g bar, T %.1f..%.1f K, gamma %.4f..%.4f", props,
                 res.p_Pa.min() / 1e5, res.p_Pa.max() / 1e5, res.T_K.min(), res.T_K.max(),
                 res.gamma.min(), res.gamma.max())
        desc = ("NASA-polynomial air" if props == "variable"
                else f"constant-c_p gas with R = {model.gas.R_J_per_kgK} J/(kg K), gamma = "
                     f"{model.gas.gamma}")
        data |= {
            f"{props}/p_Pa": Data(res.p_Pa, "Pa", f"cylinder pressure, Cantera, {desc}"),
            f"{props}/T_K": Data(res.T_K, "K", f"cylinder temperature, Cantera, {desc}"),
            f"{props}/m_kg": Data(res.m_kg, "kg", f"cylinder mass, Cantera, {desc}"),
            f"{props}/V_m3": Data(res.V_m3, "m^3", "cylinder volume of the moving-wall reactor"),
            f"{props}/gamma": Data(res.gamma, "1", "local c_p/c_v of the cylinder gas"),
        }
    write_artifact(
        snakemake.output[0], stage=snakemake.rule, params=science,
        code_sha256=snakemake.params.code,
        data={"theta_cad": Data(theta, "CAD", "crank angle, 0 = TDC of the intake stroke")}
        | data,
        attrs={"Cd": ref["Cd"], "alpha": ref["alpha"]},
    )
