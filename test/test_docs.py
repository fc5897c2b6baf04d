"""The docs as a reader meets them: the README's shape, every link resolving, the license declared once."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
#: The Quick start's second command; .ci/run runs it as it stands.
TEST_COMMAND = "python3 -m venv .venv && .venv/bin/pip install -q -r requirements-dev.txt -e . && .venv/bin/python -m pytest -q"
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
PATH = re.compile(r"`((?:hexrotor_control|hexrotor_sim|test|launch|docs)/[\w./-]+)`")
DOTTED = re.compile(r"\bhexrotor_(?:control|sim)\.[\w.]*\w")
FENCE = re.compile(r"^```.*?^```", re.S | re.M)


def markdown_files() -> list[Path]:
    """The README and every hand-written or generated markdown file under docs/."""
    return [README, *sorted((ROOT / "docs").rglob("*.md"))]


def anchors(path: Path) -> set[str]:
    """GitHub's anchors of a markdown file's headings."""
    out = set()
    for line in FENCE.sub("", path.read_text(encoding="utf-8")).splitlines():
        if line.startswith("#"):
            text = line.lstrip("#").strip().lower()
            out.add(re.sub(r"[^\w\- ]", "", text).replace(" ", "-"))
    return out


def test_every_relative_link_resolves():
    bad = []
    for md in markdown_files():
        for target in LINK.findall(FENCE.sub("", md.read_text(encoding="utf-8"))):
            if re.match(r"[a-z]+:", target):
                continue  # https:, mailto:
            file, _, anchor = target.partition("#")
            dest = (md.parent / file).resolve() if file else md
            if not dest.exists():
                bad.append(f"{md.relative_to(ROOT)}: {target} (no such file)")
            elif anchor and dest.suffix == ".md" and anchor not in anchors(dest):
                bad.append(f"{md.relative_to(ROOT)}: {target} (no such heading)")
    assert not bad, "\n".join(bad)


def test_readme_is_short_with_a_two_command_quick_start():
    text = README.read_text(encoding="utf-8")
    assert len(text.splitlines()) <= 150
    blocks = re.findall(r"^```sh\n(.*?)^```", text, re.S | re.M)
    assert len(blocks) == 2, blocks
    setup_and_fly, tests = (b.strip().splitlines() for b in blocks)
    assert all(len(line) <= 100 for line in setup_and_fly), setup_and_fly
    assert setup_and_fly[0].startswith("python3 -m venv .venv && .venv/bin/pip install")
    assert ".venv/bin/hexrotor-bringup" in setup_and_fly[-1]
    assert tests == [TEST_COMMAND]
    assert TEST_COMMAND in (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert len(re.findall(r"^!\[", text, re.M)) == 1  # one figure


def test_license_is_apache_2_as_declared():
    text = (ROOT / "LICENSE").read_text(encoding="utf-8")
    assert "Apache License" in text and "Version 2.0, January 2004" in text
    assert "END OF TERMS AND CONDITIONS" in text  # the full text, not a notice
    assert "<license>Apache-2.0</license>" in (ROOT / "package.xml").read_text(encoding="utf-8")
    assert 'license="Apache-2.0"' in (ROOT / "setup.py").read_text(encoding="utf-8")


def _defined(dotted: str) -> bool:
    """A dotted name a doc cites resolves: a module of the repository, or a name its source defines or imports."""
    parts = dotted.split(".")
    for i in range(len(parts), 0, -1):
        base = ROOT.joinpath(*parts[:i])
        for f in (base.with_suffix(".py"), base / "__init__.py"):
            if f.exists():
                if i == len(parts):
                    return True
                name = parts[i]
                defines = rf"^\s*(def|class)\s+{name}\b|^\s*{name}\s*[:=]|^\s*(from|import) .*\b{name}\b"
                return re.search(defines, f.read_text(encoding="utf-8"), re.M) is not None
    return False


def test_code_the_docs_name_exists():
    bad = []
    for md in markdown_files():
        if md.parent != ROOT / "docs" and md != README:
            continue  # the generated reports under docs/*/ name what their generator knew
        text = md.read_text(encoding="utf-8")
        bad += [f"{md.relative_to(ROOT)}: {p}" for p in PATH.findall(text) if not (ROOT / p).exists()]
        bad += [f"{md.relative_to(ROOT)}: {d}" for d in sorted(set(DOTTED.findall(text))) if not _defined(d)]
    assert not bad, "\n".join(bad)


def test_no_outside_tracker_issue_numbers():
    """Docs and code say what a thing is and why, never an issue number of a tracker the repository does not hold."""
    issue = re.compile(r"\b[Ii]ssues? #?[0-9]+\b")
    files = [README, *(p for d in ("docs", "hexrotor_control", "hexrotor_sim") for p in (ROOT / d).rglob("*") if p.suffix in (".md", ".py", ".yaml", ".json"))]
    bad = [f"{p.relative_to(ROOT)}:{i}" for p in files for i, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1) if issue.search(line)]
    assert not bad, bad


def test_performance_links_its_decision_records():
    from hexrotor_control.tools.bench.report import NOTES_HEADING, notes_section

    text = (ROOT / "docs" / "performance.md").read_text(encoding="utf-8")
    assert text.endswith("\n".join(["", *notes_section("performance_notes.md"), ""]))  # as hexrotor-bench --notes writes it
    assert text.count(NOTES_HEADING) == 1
    assert "**Tried**" in (ROOT / "docs" / "performance_notes.md").read_text(encoding="utf-8")  # the records themselves stay there
    assert "**Tried**" not in text
