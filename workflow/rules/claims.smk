# The claims table: every strand's thesis claims (data/<strand>/thesis_claims.csv) beside the
# values its claims stage computed from its artifacts (results/<strand>/claims.h5).


rule claims:
    """Claims table: every strand's thesis claims beside the values its claims stage computed, with verdicts (CSV, HTML, HDF5)"""
    message:
        "Claims table: the thesis's numbers beside the pipeline's"
    input:
        reproduced=expand(f"{RESULTS}/{{strand}}/claims.h5", strand=CLAIM_STRANDS),
        thesis=expand("data/{strand}/thesis_claims.csv", strand=CLAIM_STRANDS),
    output:
        csv=report(
            f"{RESULTS}/claims.csv",
            caption="../report/claims.rst",
            category="Claims",
        ),
        html=report(
            f"{RESULTS}/claims.html",
            caption="../report/claims.rst",
            category="Claims",
        ),
        h5=f"{RESULTS}/claims.h5",
    params:
        strands=CLAIM_STRANDS,
        code=code_hash("claims.py"),
    log:
        log_path("claims", "claims"),
    benchmark:
        bench_path("claims", "claims")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/claims.py"
