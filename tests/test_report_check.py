"""The report in a real browser (camless.report_check): it finds each fault it promises to find.

Builds a tiny Snakemake report with a good figure, a broken image, a CSV offered only as a
download, an HTML view with an empty table and a JavaScript error, and checks that headless
Chromium reports exactly those.  Skipped (with the reason) where chromium is not installed.
"""

import base64
import subprocess
import sys
from pathlib import Path

import pytest

from camless import report_check
from camless.report_check import check_report, find_chromium

SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))
PNG_1PX = ("iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8BQDwAEhQGAhKmMIQAAAABJ"
           "RU5ErkJggg==")
SNAKEFILE = """
rule make:
    output:
        report("out/fig.png", caption="cap.rst", category="A"),
        report("out/broken.png", caption="cap.rst", category="A"),
        report("out/t.csv", caption="cap.rst", category="B"),
        report("out/page.html", caption="cap.rst", category="B"),
        report("out/good.html", caption="cap.rst", category="B"),
    run:
        import base64
        open(output[0], "wb").write(base64.b64decode("{png}"))
        open(output[1], "wb").write(b"not a png")
        open(output[2], "w").write("a,b\\n1,2\\n")
        open(output[3], "w").write("<html><body><p>t</p><table><thead><tr><th>x</th></tr>"
                                   "</thead><tbody></tbody></table><script>null.x</script>"
                                   "</body></html>")
        open(output[4], "w").write("<html><body><table><tr><th>x</th></tr><tr><td>1</td>"
                                   "</tr></table></body></html>")
"""


def test_without_chromium_it_says_how_to_get_it(monkeypatch, capsys, tmp_path):
    monkeypatch.setenv("CAMLESS_CHROMIUM", str(tmp_path / "no-such-browser"))
    assert report_check.main([str(tmp_path / "report.html")]) == 2
    assert "apt-get install -y chromium" in capsys.readouterr().err


def test_a_missing_report_says_how_to_build_it(capsys, tmp_path):
    if find_chromium() is None:
        pytest.skip("chromium is not installed (apt-get install chromium)")
    assert report_check.main([str(tmp_path / "report.html")]) == 2
    assert "make report" in capsys.readouterr().err


def test_the_browser_finds_every_kind_of_fault(tmp_path):
    chromium = find_chromium()
    if chromium is None:
        pytest.skip("chromium is not installed (apt-get install chromium): "
                    "the report is not checked in a browser")
    (tmp_path / "Snakefile").write_text(SNAKEFILE.replace("{png}", PNG_1PX))
    (tmp_path / "cap.rst").write_text("A caption.\n")
    for args in (["-c1"], ["--report", "report.html"]):
        subprocess.run([SNAKEMAKE, *args], cwd=tmp_path, check=True, capture_output=True,
                       timeout=300)
    lines = []
    problems = check_report(tmp_path / "report.html", chromium, say=lines.append)
    assert "ok   figure out/fig.png" in lines and "ok   page out/good.html" in lines
    assert any(line.startswith("ok   section Workflow") for line in lines)
    found = "\n".join(problems)
    assert "out/broken.png: missing image" in found
    assert "out/t.csv: empty view (text/csv)" in found
    assert "out/page.html: empty table view" in found
    assert "JavaScript exception: TypeError" in found
    assert len(problems) == 4, found
    assert base64.b64decode(PNG_1PX)[:4] == b"\x89PNG"
