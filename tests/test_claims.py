"""camless.claims: loading, verdicts and the joined table."""

import math

import pytest

from camless.claims import (
    ClaimError,
    ThesisClaim,
    build_table,
    load_thesis_claims,
    verdict,
    write_csv,
    write_html,
)

HEADER = "claim,thesis_ref,statement,thesis_value,unit,tolerance,kind\n"


def _claim(kind="numeric", value=25.0, tol=2.5):
    return ThesisClaim("f_res", "Fig. 3.5a", "near 25 Hz", value, "Hz", tol, kind)


@pytest.mark.parametrize(("kind", "value", "reproduced", "expected"), [
    ("numeric", 25.0, 24.99, "reproduced"),
    ("numeric", 25.0, 27.6, "not reproduced"),
    ("numeric", 25.0, 22.5, "reproduced"),
    ("upper", 0.1, 0.05, "reproduced"),
    ("upper", 0.1, 0.2, "not reproduced"),
    ("lower", 1000.0, 1500.0, "reproduced"),
    ("lower", 1000.0, 999.0, "not reproduced"),
    ("boolean", 1.0, 1.0, "reproduced"),
    ("boolean", 1.0, 0.0, "not reproduced"),
    ("numeric", 25.0, math.nan, "not computed"),
])
def test_verdict(kind, value, reproduced, expected):
    assert verdict(_claim(kind, value), reproduced) == expected


def test_table_requires_every_claim_and_only_known_ones():
    claims = [_claim()]
    rows = build_table(claims, {"f_res": 24.9863})
    assert rows == [{"claim": "f_res", "statement": "near 25 Hz", "thesis_ref": "Fig. 3.5a",
                     "thesis_value": "25",
                     "reproduced_value": "24.9863", "unit": "Hz", "tolerance": "2.5",
                     "verdict": "reproduced"}]
    with pytest.raises(ClaimError, match="no reproduced value for claim.*f_res"):
        build_table(claims, {})
    with pytest.raises(ClaimError, match="without a thesis claim: other"):
        build_table(claims, {"f_res": 25.0, "other": 1.0})


def test_load_and_write(tmp_path, repo):
    claims = load_thesis_claims(repo / "data/actuator/thesis_claims.csv")
    assert claims[0].claim == "h1_resonance_frequency" and claims[0].kind == "numeric"
    out = write_csv(build_table(claims, {"h1_resonance_frequency": 25.1}), tmp_path / "c.csv")
    assert out.read_text().splitlines()[0] == (
        "claim,thesis_ref,thesis_value,reproduced_value,unit,tolerance,verdict")
    page = write_html(build_table(claims, {"h1_resonance_frequency": 25.1}),
                      tmp_path / "c.html").read_text()
    assert "<th>statement</th>" in page and claims[0].statement.split()[0] in page


@pytest.mark.parametrize(("body", "match"), [
    ("Bad-Id,r,s,1,Hz,0,numeric\n", "not snake_case"),
    ("ok,r,s,1,Hz,0,maybe\n", "kind 'maybe'"),
    ("ok,r,s,one,Hz,0,numeric\n", "must be numbers"),
    ("ok,r,s,1,Hz,0,numeric\nok,r,s,2,Hz,0,numeric\n", "duplicate claim id"),
])
def test_bad_thesis_claims(tmp_path, body, match):
    p = tmp_path / "thesis_claims.csv"
    p.write_text(HEADER + body)
    with pytest.raises(ClaimError, match=match):
        load_thesis_claims(p)


def test_every_strand_claims_file_is_valid(repo):
    files = sorted(repo.glob("data/*/thesis_claims.csv"))
    assert files
    ids = [c.claim for f in files for c in load_thesis_claims(f)]
    assert len(ids) == len(set(ids)), "claim ids must be unique across strands"
