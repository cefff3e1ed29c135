"""The project is self-contained: its docs exist, it cites only its own documents, and every
relative link in README and docs/ resolves."""

import re
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def _tracked():
    out = subprocess.run(["git", "ls-files"], cwd=REPO, capture_output=True, text=True)
    if out.returncode != 0:  # not a git checkout (e.g. a copied tree): every file
        return [p for p in REPO.rglob("*") if p.is_file() and ".venv" not in p.parts]
    return [REPO / line for line in out.stdout.splitlines()]


def test_design_document_exists_and_covers_its_parts():
    text = (REPO / "docs/design.md").read_text()
    for heading in ("Architecture", "Open choices", "Honest substitutes", "Numerical pitfalls"):
        assert re.search(rf"^## \d\. {heading}", text, re.M), heading


def test_nothing_cites_documents_outside_the_project():
    offenders = []
    for path in _tracked():
        if path.suffix not in {".py", ".md", ".yaml", ".smk", ".rst", ".csv", ".toml", ""}:
            continue
        if path == Path(__file__).resolve() or not path.is_file():
            continue
        text = path.read_text(errors="replace")
        if "DESIGN.md" in text or "../shared" in text:
            offenders.append(str(path.relative_to(REPO)))
    assert not offenders, f"cite docs/design.md instead: {offenders}"


def test_relative_links_resolve():
    broken = []
    for doc in [REPO / "README.md", *sorted((REPO / "docs").glob("*.md"))]:
        for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", doc.read_text()):
            if "://" in target:
                continue
            if not (doc.parent / target).exists():
                broken.append(f"{doc.name}: {target}")
    assert not broken, broken
