"""Docstrings and comments cite the project's own pages: every ``docs/NAME.md`` they name
exists, every quoted section of it is a heading there, and none cites a page that does not
ship (``LANGUAGE.md``)."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SOURCES = sorted([*ROOT.glob("almove/**/*.py"), ROOT / "grammar" / "al.lark"])
# `docs/motion.md, "Cartesian motion"`, `docs/language.md, section 3 "print"`, `("Profiles", "Durations")`
CITATION = re.compile(r'docs/(\w+)\.md(?:[,;]? ?\(?(?:section \d+ )?((?:"[^"\n]+"(?:, )?)+))?')


def _headings(page: str) -> list[str]:
    return [line.lstrip("#").strip() for line in (ROOT / "docs" / page).read_text().splitlines()
            if line.startswith("#")]


def test_cited_pages_and_sections_exist():
    cited = 0
    for path in SOURCES:
        for match in CITATION.finditer(path.read_text()):
            page = f"{match.group(1)}.md"
            assert (ROOT / "docs" / page).is_file(), f"{path}: cites docs/{page}"
            for section in re.findall(r'"([^"]+)"', match.group(2) or ""):
                assert any(section in h for h in _headings(page)), f"{path}: docs/{page} has no section {section!r}"
            cited += 1
    assert cited >= 11


def test_nothing_cites_a_page_that_does_not_ship():
    for path in SOURCES:
        assert "LANGUAGE.md" not in path.read_text(), path
