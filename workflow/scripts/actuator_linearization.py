"""Equilibrium and linearization of the stabilized actuator -> results/actuator/linearization.h5."""

from camless.actuator.equilibrium import equilibrium
from camless.actuator.linear import linear_coefficients, linearize
from camless.actuator.params import TABLE_3_1_UNITS, InnerLoop, load_table_3_1
from camless.artifacts import Data, write_artifact
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    cfg = science["inner_loop"]
    params = load_table_3_1(snakemake.input.table)
    loop = InnerLoop(k_st=cfg["k_st_A_per_m"], x_peq=cfg["x_peq_mm"] * 1e-3)
    eq = equilibrium(params, loop)
    model = linearize(params, loop)
    coeffs = linear_coefficients(params, loop, eq)
    log.info("p_ceq = %.6g MPa, p_seq = %.6g MPa, p_req = %.6g MPa",
             eq.p_ceq / 1e6, eq.p_seq / 1e6, eq.p_req / 1e6)
    log.info("eigenvalues of A1 [1/s]: %s", model.eigenvalues)
    science["table_3_1"] = params.as_dict()
    write_artifact(
        snakemake.output[0],
        stage=snakemake.rule,
        params=science,
        code_sha256=snakemake.params.code,
        data={
            f"table_3_1/{k}": Data(v, TABLE_3_1_UNITS[k], "Table 3.1")
            for k, v in params.as_dict().items()
        } | {
            "equilibrium/x_peq": Data(eq.x_peq, "m", "equilibrium piston position"),
            "equilibrium/p_ceq": Data(eq.p_ceq, "Pa", "(k_p x_peq + F_pre)/A_c"),
            "equilibrium/p_seq": Data(eq.p_seq, "Pa", "p_s - p_ceq"),
            "equilibrium/p_req": Data(eq.p_req, "Pa", "p_ceq - p_r"),
            "inner_loop/k_st": Data(loop.k_st, "A/m", "inner-loop proportional gain"),
            "linear/A": Data(model.A, "1/s (row-scaled SI)", "A_1 of (3.37), state (3.34)"),
            "linear/B": Data(model.B, "SI", "B_0 of (3.37)"),
            "linear/C": Data(model.C, "1", "C_1 of (3.38)"),
            "linear/D": Data(model.D, "1", "feedthrough (zero)"),
            "linear/state_names": Data(list(model.state_names), "", "state (3.34)"),
            "linear/state_units": Data(list(model.state_units), "", "units of the state"),
            "linear/eigenvalues": Data(model.eigenvalues, "1/s", "eigenvalues of A_1"),
            "linear/a_ij": Data([coeffs[k] for k in sorted(coeffs)], "SI",
                                "a_ij after (3.38), in order of linear/a_ij_names"),
            "linear/a_ij_names": Data(sorted(coeffs), "", "names of linear/a_ij"),
        },
    )
