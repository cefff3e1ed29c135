"""House rules of the workflow and the library, checked on the source tree.

- every rule has ``log:``, ``benchmark:`` and a ``code=code_hash(...)`` param, and runs a script;
- scripts never read ``config`` (settings reach them through ``params:``);
- the library never imports snakemake, and physics never imports plotting.
"""

import ast
import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
RULE_FILES = sorted((REPO / "workflow/rules").glob("*.smk"))
SCRIPTS = sorted((REPO / "workflow/scripts").glob("*.py"))
LIBRARY = sorted((REPO / "src/camless").rglob("*.py"))


def _rules():
    for path in RULE_FILES:
        text = path.read_text()
        for m in re.finditer(r"^rule (\w+):\n(.*?)(?=^\S|\Z)", text, re.M | re.S):
            yield path.name, m.group(1), m.group(2)


RULES = [r for r in _rules() if r[1] != "all"]


def test_there_are_rules():
    assert len(RULES) >= 5


@pytest.mark.parametrize(("file", "name", "body"), RULES, ids=[r[1] for r in RULES])
def test_rule_has_log_benchmark_code_hash_and_script(file, name, body):
    for directive in ("log:", "benchmark:", "script:", "conda:"):
        assert f"    {directive}" in body, f"{file}: rule {name} has no {directive}"
    assert "code=code_hash(" in body, f"{file}: rule {name} does not pass params.code"


@pytest.mark.parametrize("script", SCRIPTS, ids=[s.name for s in SCRIPTS])
def test_scripts_do_not_read_config(script):
    text = script.read_text()
    assert "snakemake.config" not in text and "config[" not in text, script.name
    assert "stage_log(" in text, f"{script.name}: log progress and failures via stage_log"


@pytest.mark.parametrize("module", LIBRARY, ids=[str(m.relative_to(REPO / "src")) for m in LIBRARY])
def test_library_import_direction(module):
    tree = ast.parse(module.read_text())
    imported = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            imported.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            imported.add(node.module)
    assert not any(n.split(".")[0] == "snakemake" for n in imported), module
    if "plots" not in module.relative_to(REPO / "src/camless").parts:
        assert not any(n.startswith("camless.plots") or n == "matplotlib"
                       or n.startswith("matplotlib.") for n in imported), module


@pytest.mark.parametrize("script", SCRIPTS, ids=[s.name for s in SCRIPTS])
def test_scripts_write_outputs_atomically(script):
    """Outputs go through write_artifact, save_figure or atomic_open, never a plain open()."""
    text = script.read_text()
    plain = re.findall(r"open\(snakemake\.output[^)]*\"w|\.write_text\(|\.to_csv\(", text)
    assert not plain, f"{script.name}: write outputs with camless.artifacts.atomic_open"


def test_test_file_names_are_unique():
    """pytest imports test modules by basename (rootdir-relative, no packages): two
    ``test_plots.py`` in different strands stop the whole collection."""
    names = [p.name for p in (REPO / "tests").rglob("test_*.py")]
    dup = sorted({n for n in names if names.count(n) > 1})
    assert not dup, f"rename to a strand-specific name: {dup}"
