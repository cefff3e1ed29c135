# The coverage page: every thesis figure and claim of chapters 2-4 with its status (reproduced,
# reproduced with a stated difference, not reproduced and why, not yet built), read at job time
# from the figure files the strands produce (results/<strand>/fig_<ch>_<n>[panel]_<slug>.png),
# their captions and the claims table (camless.coverage).  Included last: every strand has
# appended its figures to ALL_TARGETS by now, so a new strand's figures appear without an edit.

import os as _os
import re as _re

from camless.coverage import caption_references, config_value

# CSV (and TSV) tables in the report.  The report shows PNG, HTML and PDF results in place but offers any
# other file only as a data: URL opened in a new tab, which Chromium leaves blank (the "eye icon
# shows nothing").  So every CSV a rule flags with report() is shown as an HTML table instead
# (camless.report_html): a generated rule report_table_<name> renders it with the CSV's caption,
# category and subcategory, and the CSV itself leaves the report (the page links it for
# download).  A rule that already flags an HTML page beside its CSV (claims) keeps that page.
REPORT_TABLES = {}  # csv path -> (rule name, html path, report flag of the csv)
for _producer in list(workflow.rules):
    _htmls = [o for o in _producer.output if is_flagged(o, "report") and str(o).endswith(".html")]
    for _out in _producer.output:
        if not (is_flagged(_out, "report") and str(_out).endswith((".csv", ".tsv"))):
            continue
        if _out.contains_wildcard():
            raise WorkflowError(f"rule {_producer.name}: report CSV {_out} has wildcards; "
                                "report.smk renders only fixed paths as table views")
        if not _htmls:
            _stem = str(_out)[: -len(".csv")]  # .csv and .tsv alike
            REPORT_TABLES[str(_out)] = (
                _re.sub(r"\W+", "_", f"report_table_{_stem[len(RESULTS) + 1 :]}"),
                f"{_stem}_table.html",
                _out.flags["report"],
            )
        del _out.flags["report"]

for _csv, (_name, _html, _flag) in REPORT_TABLES.items():

    rule:
        """HTML table view of a CSV result, for the report (camless.report_html)"""
        name:
            _name
        message:
            f"Report: table view of {_csv}"
        input:
            csv=_csv,
        output:
            report(
                _html,
                caption=_os.path.relpath(_flag.caption.get_path_or_uri(secret_free=True),
                                         ROOT / "workflow/rules"),
                category=_flag.category,
                subcategory=_flag.subcategory,
            ),
        params:
            code=code_hash("report_table.py"),
        log:
            log_path("report", _name),
        benchmark:
            bench_path("report", _name)
        conda:
            "../envs/camless.yaml"
        script:
            "../scripts/report_table.py"

    ALL_TARGETS.append(_html)

# thesis figures by their names (fig_<digit>...), among the targets and every rule's fixed
# report outputs; camless.coverage checks the names strictly
_REPORTED = [str(o) for _producer in workflow.rules for o in _producer.output
             if is_flagged(o, "report") and not o.contains_wildcard()]
COVERAGE_FIGURES = sorted({t for t in [*map(str, ALL_TARGETS), *_REPORTED]
                           if _re.match(r"fig_\d", Path(t).name) and t.endswith(".png")})
COVERAGE_CAPTIONS = [report_caption(t) for t in COVERAGE_FIGURES]
# the config values the captions show ({{ snakemake.config[...] }}), so that the page can too
COVERAGE_VALUES = {}
for _caption in sorted(set(COVERAGE_CAPTIONS)):
    for _expr in caption_references((ROOT / _caption).read_text()):
        try:
            COVERAGE_VALUES[_expr] = config_value(config, _expr)
        except (KeyError, IndexError, TypeError):
            raise WorkflowError(f"{_caption}: {_expr} names no config value") from None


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
        csv=f"{RESULTS}/coverage.csv",
    params:
        figure_captions=digest(dict(zip(COVERAGE_FIGURES, COVERAGE_CAPTIONS, strict=True)),
                               "figure_captions"),
        caption_values=digest(COVERAGE_VALUES, "caption_values"),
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
