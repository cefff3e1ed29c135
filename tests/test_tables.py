"""The shared parameter-table reader and the engine's Table 2.1 (the actuator's Table 3.1 is
tested in tests/actuator/test_params.py)."""

from pathlib import Path

import pytest

from camless.actuator.params import load_table_3_1
from camless.engine.table import REQUIRED_SYMBOLS, load_table_2_1
from camless.tables import TableError, read_parameter_table

ROOT = Path(__file__).resolve().parents[1]
TABLE_2_1 = ROOT / "data/engine/table_2_1.csv"


def test_table_2_1_in_si():
    t = load_table_2_1(TABLE_2_1)
    assert set(REQUIRED_SYMBOLS) <= t.keys()
    assert t["B"] == 0.086 and t["V_d"] == pytest.approx(0.499e-3) and t["p_im"] == 55e3


@pytest.mark.parametrize(("edit", "match"), [
    (lambda t: t.replace("B,86,mm,0.086,m", "B,86,mm,0.086,mm"), r"B has unit 'mm', expected 'm'"),
    (lambda t: t.replace("l,146,mm,0.146,", "l,146,mm,long,"), "value of l is not a number"),
    (lambda t: t.replace("T_wall,400,K,400,K,cylinder wall temperature,Table 2.1\n", ""),
     "missing symbol.*T_wall"),
    (lambda t: t + "B,90,mm,0.090,m,again,x\n", "'B' appears twice"),
    (lambda t: t + "zeta,1,1,1,1,unknown,x\n", "unknown symbol 'zeta'"),
    (lambda t: t.replace("si_value,si_unit", "v,u"), "header must contain"),
])
def test_bad_table_2_1_names_file_line_and_problem(tmp_path, edit, match):
    path = tmp_path / "t.csv"
    path.write_text(edit(TABLE_2_1.read_text()))
    with pytest.raises(TableError, match=match) as info:
        load_table_2_1(path)
    assert str(path) in str(info.value)


def test_optional_symbols_may_be_absent(tmp_path):
    path = tmp_path / "t.csv"
    path.write_text("symbol,value,unit\n# a comment\na,1.5,m\n")
    assert read_parameter_table(path, {"a": "m", "b": "s"}, required=["a"]) == {"a": 1.5}
    with pytest.raises(TableError, match="missing symbol.*b"):
        read_parameter_table(path, {"a": "m", "b": "s"})


def test_line_numbers_count_comments(tmp_path):
    path = tmp_path / "t.csv"
    path.write_text("# c\nsymbol,value,unit\n# c\na,x,m\n")
    with pytest.raises(TableError, match="line 4: value of a"):
        read_parameter_table(path, {"a": "m"})


@pytest.mark.parametrize("content", [None, b"\xff\xfe\x00binary"])
def test_unreadable_file(tmp_path, content):
    path = tmp_path / "t.csv"
    if content is not None:
        path.write_bytes(content)
    with pytest.raises(TableError, match="cannot read"):
        read_parameter_table(path, {"a": "m"})


def _line_of(text, prefix):
    return next(n for n, ln in enumerate(text.splitlines(), start=1) if ln.startswith(prefix))


@pytest.mark.parametrize(("old", "new", "match"), [
    ("B,86,mm,0.086,m", "B,-86,mm,-0.086,m", r"B = -0.086 m is outside the physical range"),
    ("B,86,mm,0.086,m", "B,nan,mm,nan,m", r"B is 'nan', not a finite number"),
    ("B,86,mm,0.086,m", "B,86,mm,inf,m", r"si_value of B is 'inf', not a finite number"),
    ("r_c,9.8,1,9.8,1", "r_c,0.98,1,0.98,1", r"r_c = 0.98 1 is outside the physical range"),
    ("B,86,mm,0.086,m", "B,86,mm,0.86,m", r"B = 0.86 m is outside the physical range"),
    ("B,86,mm,0.086,m", "B,86,mm,0.096,m", r"B: columns 'value' and 'si_value' disagree: 86 mm "
                                           r"is 0.086 m, but the SI column says 0.096 m"),
    ("p_im,0.55,bar,55000,Pa", "p_im,0.65,bar,55000,Pa", r"p_im: columns 'value' and "
                                                         r"'si_value' disagree"),
])
def test_engine_table_physical_range_and_units_at_parse_time(tmp_path, old, new, match):
    text = TABLE_2_1.read_text()
    assert old in text
    path = tmp_path / "t.csv"
    path.write_text(text.replace(old, new))
    with pytest.raises(TableError, match=match) as info:
        load_table_2_1(path)
    assert f"{path}: line {_line_of(text, old)}:" in str(info.value)


def test_a_table_saved_by_a_spreadsheet_reads_the_same(tmp_path):
    """UTF-8 byte-order mark and CRLF line ends (Excel's 'CSV UTF-8')."""
    path = tmp_path / "t.csv"
    path.write_bytes(b"\xef\xbb\xbf" + TABLE_2_1.read_text().replace("\n", "\r\n").encode())
    assert load_table_2_1(path) == load_table_2_1(TABLE_2_1)
    table_3_1 = ROOT / "data/actuator/table_3_1.csv"
    path.write_bytes(b"\xef\xbb\xbf" + table_3_1.read_text().replace("\n", "\r\n").encode())
    assert load_table_3_1(path) == load_table_3_1(table_3_1)


def test_a_table_in_another_encoding_says_so(tmp_path):
    path = tmp_path / "t.csv"
    path.write_bytes(TABLE_2_1.read_text().replace("bore", "bore \u00b5").encode("cp1252"))
    with pytest.raises(TableError, match=r"not UTF-8 text.*save it as 'CSV UTF-8'"):
        load_table_2_1(path)


@pytest.mark.parametrize("bad", ["nan", "inf", "-inf"])
def test_actuator_table_rejects_non_finite_values_naming_the_line(tmp_path, bad):
    src = ROOT / "data/actuator/table_3_1.csv"
    text = src.read_text()
    path = tmp_path / "t.csv"
    path.write_text(text.replace("m_p,0.120,kg", f"m_p,{bad},kg"))
    with pytest.raises(TableError, match=rf"line {_line_of(text, 'm_p,')}: value of m_p is"):
        load_table_3_1(path)
