"""camless.codehash: the library closure of a workflow script."""

import shutil

from camless.codehash import code_sha256, module_closure


def _rel(paths, src):
    return {p.relative_to(src).as_posix() for p in paths}


def test_closure_follows_imports_transitively(repo):
    src = repo / "src"
    closure = _rel(module_closure(repo / "workflow/scripts/actuator_linearization.py", src), src)
    # direct imports, their package __init__ files, and modules they import in turn
    assert {"camless/__init__.py", "camless/actuator/__init__.py",
            "camless/actuator/linear.py", "camless/actuator/equilibrium.py",
            "camless/actuator/params.py", "camless/artifacts.py",
            "camless/runlog.py"} <= closure
    assert "camless/plots/actuator.py" not in closure
    assert "camless/claims.py" not in closure


def test_plot_script_closure(repo):
    src = repo / "src"
    closure = _rel(module_closure(repo / "workflow/scripts/plot_actuator_h1.py", src), src)
    assert {"camless/plots/__init__.py", "camless/plots/_style.py",
            "camless/plots/actuator.py", "camless/artifacts.py"} <= closure
    assert "camless/actuator/linear.py" not in closure


def test_relative_imports_are_followed(tmp_path):
    pkg = tmp_path / "src/camless"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "sub/__init__.py").write_text("from .a import f\n")
    (pkg / "sub/a.py").write_text("from ..b import g\n")
    (pkg / "b.py").write_text("import math\n")
    script = tmp_path / "s.py"
    script.write_text("import camless.sub\n")
    assert _rel(module_closure(script, tmp_path / "src"), tmp_path / "src") == {
        "camless/__init__.py", "camless/sub/__init__.py", "camless/sub/a.py", "camless/b.py"}


def test_hash_changes_only_with_used_modules(tmp_path, repo):
    shutil.copytree(repo / "src", tmp_path / "src")
    shutil.copytree(repo / "workflow/scripts", tmp_path / "scripts")
    script = tmp_path / "scripts/plot_actuator_h1.py"
    before = code_sha256(script, tmp_path / "src")
    with open(tmp_path / "src/camless/actuator/linear.py", "a") as fh:
        fh.write("\n# unrelated edit\n")
    assert code_sha256(script, tmp_path / "src") == before
    with open(tmp_path / "src/camless/plots/actuator.py", "a") as fh:
        fh.write("\n# edit\n")
    assert code_sha256(script, tmp_path / "src") != before
