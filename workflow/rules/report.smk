# The coverage page: every thesis figure and claim of chapters 2-4 with its status (reproduced,
# reproduced with a stated difference, not reproduced and why, not yet built), read at job time
# from the figure files the strands produce (results/<strand>/fig_<ch>_<n>[panel]_<slug>.png),
# their captions and the claims table (camless.coverage).  Included last: every strand has
# appended its figures to ALL_TARGETS by now, so a new strand's figures appear without an edit.

import re as _re

from camless.coverage import caption_references, config_value

# thesis figures by their names (fig_<digit>...); camless.coverage checks the names strictly
COVERAGE_FIGURES = sorted({str(t) for t in ALL_TARGETS
                           if _re.match(r"fig_\d", Path(str(t)).name) and str(t).endswith(".png")})
COVERAGE_CAPTIONS = [report_caption(t) for t in COVERAGE_FIGURES]
# the config values the captions show ({{ snakemake.config[...] }}), so that the page can too
COVERAGE_VALUES = {expr: config_value(config, expr)
                   for caption in sorted(set(COVERAGE_CAPTIONS))
                   for expr in caption_references((ROOT / caption).read_text())}


rule coverage:
    """Coverage page: status of every thesis figure and claim of chapters 2-4, from the figures' names and captions and the claims table"""
    message:
        f"Coverage: {len(COVERAGE_FIGURES)} figure files, every thesis figure and claim of chapters 2-4"
    input:
        thesis_figures="data/coverage/thesis_figures.csv",
        claims=rules.claims.output.csv,
        figures=COVERAGE_FIGURES,
        captions=sorted(set(COVERAGE_CAPTIONS)),
    output:
        html=report(
            f"{RESULTS}/coverage.html",
            caption="../report/coverage.rst",
            category="Coverage",
        ),
        csv=report(
            f"{RESULTS}/coverage.csv",
            caption="../report/coverage.rst",
            category="Coverage",
        ),
    params:
        figure_captions=dict(zip(COVERAGE_FIGURES, COVERAGE_CAPTIONS, strict=True)),
        caption_values=COVERAGE_VALUES,
        code=code_hash("report_coverage.py"),
    log:
        log_path("report", "coverage"),
    benchmark:
        bench_path("report", "coverage")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/report_coverage.py"


ALL_TARGETS.extend(rules.coverage.output)
