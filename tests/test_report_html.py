"""CSV tables as HTML pages for the report (camless.report_html)."""

import base64
import re

import pytest

from camless.report_html import table_page, write_table_page


def test_a_table_page_holds_every_row_and_the_csv_itself(tmp_path):
    text = "# a note\na,b\n1,<2>\n3,4\n"
    (tmp_path / "t.csv").write_text(text)
    page = write_table_page(tmp_path / "t.csv", tmp_path / "t.html").read_text()
    assert "<p>a note</p>" in page and "2 rows, 2 columns" in page
    assert page.count("<tr>") == 3 and "&lt;2&gt;" in page
    b64 = re.search(r'href="data:text/csv;charset=utf-8;base64,([^"]+)"', page).group(1)
    assert base64.b64decode(b64).decode() == text


def test_a_csv_without_header_is_an_error():
    with pytest.raises(ValueError, match="x.csv: no header row"):
        table_page("# only a comment\n", "t", "x.csv")


def test_a_tsv_is_split_on_tabs(tmp_path):
    (tmp_path / "t.tsv").write_text("a\tb\n1\t2\n")
    page = write_table_page(tmp_path / "t.tsv", tmp_path / "t.html").read_text()
    assert "<th>a</th><th>b</th>" in page and "data:text/tab-separated-values" in page
