"""The shared parameter-table reader and the engine's Table 2.1 (the actuator's Table 3.1 is
tested in tests/actuator/test_params.py)."""

from pathlib import Path

import pytest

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
