"""camless.claims: loading, verdicts, the joined table and its headline."""

import csv
import io
import math

import numpy as np
import pytest

from camless.claims import (
    COLUMNS,
    THESIS_COLUMNS,
    ClaimError,
    ThesisClaim,
    build_table,
    claims_data,
    headline,
    load_thesis_claims,
    peak_frequency_tolerance,
    verdict,
    write_csv,
    write_html,
)

HEADER = ",".join(THESIS_COLUMNS) + "\n"
GOOD = 'f_res,Fig. 3.5a,independent,=±,25,2.5,Hz,near 25 Hz,peak at {value:.1f} Hz,"read off"\n'


def _claim(comparison="=±", value=25.0, tol=2.5, kind="independent"):
    if comparison == "true":
        value = tol = None
    elif comparison != "=±":
        tol = None
    return ThesisClaim("f_res", "Fig. 3.5a", kind, comparison, value, tol, "Hz", "near 25 Hz",
                       "peak at {value:.2f} Hz", "read off the figure")


@pytest.mark.parametrize(("comparison", "value", "ours", "holds", "expected"), [
    ("=±", 25.0, 24.99, -1, "reproduced"),
    ("=±", 25.0, 27.6, -1, "not reproduced"),
    ("=±", 25.0, 22.5, -1, "reproduced"),
    ("≤", 0.1, 0.05, -1, "reproduced"),
    ("≤", 0.1, 0.2, -1, "not reproduced"),
    ("≥", 1000.0, 1500.0, -1, "reproduced"),
    ("≥", 1000.0, 999.0, -1, "not reproduced"),
    ("true", None, 1.03, 1, "reproduced"),
    ("true", None, 0.97, 0, "not reproduced"),
    ("=±", 25.0, math.nan, -1, "not computed"),
    ("true", None, math.nan, -1, "not computed"),
])
def test_verdict(comparison, value, ours, holds, expected):
    assert verdict(_claim(comparison, value), ours, holds) == expected


def test_holds_must_match_the_comparison():
    with pytest.raises(ClaimError, match="needs holds = 1 or 0"):
        verdict(_claim("true"), 1.2, -1)
    with pytest.raises(ClaimError, match="only 'true' claims take it"):
        verdict(_claim("=±"), 25.0, 1)


def test_table_rows_say_what_kind_and_both_statements():
    rows = build_table([_claim()], {"f_res": 24.9863}, strand="actuator")
    assert list(rows[0]) == list(COLUMNS)
    row = rows[0]
    assert row["statement"] == "thesis: near 25 Hz\nours: peak at 24.99 Hz"
    assert (row["kind"], row["comparison"], row["tolerance"], row["verdict"]) == (
        "independent", "=±", "2.5", "reproduced")
    bound = build_table([_claim("≤", 0.1)], {"f_res": 0.05})[0]
    assert bound["tolerance"] == "" and bound["thesis_value"] == "0.1"  # no "tolerance 0"
    yes_no = build_table([_claim("true")], {"f_res": 1.03}, {"f_res": 1})[0]
    assert yes_no["reproduced_value"] == "1.03"  # the measured quantity, not only "true"
    assert yes_no["statement"].endswith("(holds)") and yes_no["verdict"] == "reproduced"


def test_table_requires_every_claim_and_only_known_ones():
    with pytest.raises(ClaimError, match="no reproduced value for claim.*f_res"):
        build_table([_claim()], {})
    with pytest.raises(ClaimError, match="without a thesis claim: other"):
        build_table([_claim()], {"f_res": 25.0, "other": 1.0})


def test_headline_counts_only_independent_and_recovery():
    claims = [ThesisClaim(f"c{i}", "r", kind, "=±", 1.0, 0.1, "1", "s", "{value}", "why")
              for i, kind in enumerate(("independent", "recovery", "by construction",
                                        "structural", "independent"))]
    rows = build_table(claims, {"c0": 1.0, "c1": 1.05, "c2": 1.0, "c3": 1.0, "c4": 3.0})
    assert headline(rows) == {"counted": 3, "reproduced": 2, "not_reproduced": 1,
                              "not_computed": 0, "other": 2, "other_reproduced": 2}


def test_claims_data_layout():
    data = claims_data({"a": 1.5, "b": 0.9}, {"b": False})
    assert list(data["claim"].values) == ["a", "b"]
    np.testing.assert_array_equal(data["holds"].values, np.array([-1, 0], dtype=np.int8))
    with pytest.raises(ClaimError, match="without a value: c"):
        claims_data({"a": 1.0}, {"c": True})


def test_csv_and_html(tmp_path):
    rows = build_table([_claim()], {"f_res": 25.1})
    out = write_csv(rows, tmp_path / "c.csv")
    back = list(csv.DictReader(io.StringIO(out.read_text())))
    assert tuple(back[0]) == COLUMNS and back[0]["statement"].count("\n") == 1
    page = write_html(rows, tmp_path / "c.html").read_text()
    assert "1 of 1</b> independent and recovery claims reproduced" in page
    assert "thesis: near 25 Hz<br>ours: peak at 25.10 Hz" in page
    # the apart section is empty: a note, not an empty table; the CSV is linked for download
    assert "<p><i>none</i></p>" in page and page.count("<table>") == 1
    page = write_html(rows, tmp_path / "c.html", out).read_text()
    assert 'download="c.csv" href="data:text/csv' in page


@pytest.mark.parametrize(("body", "match"), [
    (GOOD.replace("f_res", "Bad-Id"), "not snake_case"),
    (GOOD.replace("independent", "maybe"), "kind 'maybe'"),
    (GOOD.replace("=±", "~"), "comparison '~'"),
    (GOOD.replace(",25,", ",twenty-five,"), "thesis_value 'twenty-five' is not a number"),
    (GOOD.replace(",2.5,", ",nan,"), "not finite"),
    (GOOD.replace(',"read off"', ","), "tolerance_reason is empty"),
    (GOOD.replace("=±,25,2.5", "true,25,"), "has no thesis_value or tolerance"),
    (GOOD.replace("=±,25,2.5", "≤,25,2.5"), "leave tolerance empty"),
    (GOOD.replace("{value:.1f}", "{val}"), "not a format template"),
    (GOOD + GOOD, "duplicate claim id"),
])
def test_bad_thesis_claims(tmp_path, body, match):
    p = tmp_path / "thesis_claims.csv"
    p.write_text(HEADER + body)
    with pytest.raises(ClaimError, match=match):
        load_thesis_claims(p)


def test_old_column_layout_is_rejected_with_the_expected_columns(tmp_path):
    p = tmp_path / "thesis_claims.csv"
    p.write_text("claim,thesis_ref,statement,thesis_value,unit,tolerance,kind\n"
                 "x,r,s,1,Hz,0,numeric\n")
    with pytest.raises(ClaimError, match="columns must be claim,thesis_ref,kind,comparison"):
        load_thesis_claims(p)


def test_a_spreadsheet_saved_file_reads(tmp_path):
    p = tmp_path / "thesis_claims.csv"
    p.write_bytes(("\ufeff" + HEADER + GOOD).replace("\n", "\r\n").encode())
    assert load_thesis_claims(p)[0].tolerance == 2.5


def test_every_strand_claims_file_is_valid(repo):
    files = sorted(repo.glob("data/*/thesis_claims.csv"))
    assert files
    claims = [c for f in files for c in load_thesis_claims(f)]
    ids = [c.claim for c in claims]
    assert len(ids) == len(set(ids)), "claim ids must be unique across strands"


def test_one_peak_frequency_rule_across_strands(repo):
    """Every peak-frequency claim of every strand uses camless.claims.peak_frequency_tolerance."""
    peaks = [c for f in sorted(repo.glob("data/*/thesis_claims.csv"))
             for c in load_thesis_claims(f)
             if ("peak" in c.claim or "resonance" in c.claim)
             and c.unit == "Hz" and c.comparison == "=±"]
    assert peaks
    for c in peaks:
        assert c.tolerance == pytest.approx(peak_frequency_tolerance(c.thesis_value)), c.claim
    assert peak_frequency_tolerance(25.0) == 2.5 and peak_frequency_tolerance(0.0) == 1.0
