"""Every link of the docs reaches its target (new-user trial 6: docs/scenarios.md linked [limits](#limits)
with no such anchor, and eight scenario comments and the docs cited validation.md, which the repository
did not hold)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = sorted([ROOT / "README.md", *(ROOT / "docs").glob("*.md")])
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")


def anchors(path: Path) -> set[str]:
    """GitHub's heading anchors of a Markdown file (lower case, punctuation dropped, spaces to '-') and
    its explicit ``<a id="...">`` anchors."""
    text = path.read_text(encoding="utf-8")
    text = re.sub(r"```.*?```", "", text, flags=re.S)
    out = set(re.findall(r'<a id="([^"]+)"', text))
    for heading in re.findall(r"^#{1,6} +(.+?) *$", text, flags=re.M):
        slug = re.sub(r"[^\w\- ]", "", heading.strip().lower().replace("`", "")).replace(" ", "-")
        out.add(slug)
    return out


def links(path: Path) -> list[str]:
    text = re.sub(r"```.*?```", "", path.read_text(encoding="utf-8"), flags=re.S)
    text = re.sub(r"`[^`\n]*`", "", text)
    return [t for t in LINK.findall(text) if not t.startswith(("http://", "https://", "mailto:"))]


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: p.name)
def test_every_relative_link_and_anchor_of_the_docs_resolves(doc):
    missing = []
    for target in links(doc):
        file, _, anchor = target.partition("#")
        path = (doc.parent / file).resolve() if file else doc
        if not path.exists():
            missing.append(f"{target}: no file {path}")
        elif anchor and path.suffix == ".md" and anchor not in anchors(path):
            missing.append(f"{target}: no anchor '#{anchor}' in {path.name}")
    assert not missing, "\n".join(missing)


def test_the_limits_link_of_the_scenario_docs_has_its_anchor():
    assert "limits" in anchors(ROOT / "docs" / "scenarios.md")


def test_every_section_of_validation_md_cited_by_a_scenario_or_doc_is_in_the_repository():
    sections = set(re.findall(r"^## (\d+)\.", (ROOT / "docs" / "validation.md").read_text(encoding="utf-8"), re.M))
    cited = {}
    for path in [*ROOT.glob("scenarios/**/*.yaml"), *DOCS]:
        for cite in re.findall(r"validation\.md\)? (§[\d, §]+)", path.read_text(encoding="utf-8")):
            for number in re.findall(r"\d+", cite):
                cited.setdefault(number, []).append(path.name)
    assert len(cited) >= 4 and sum(map(len, cited.values())) >= 9      # the examples' comments and the docs
    assert set(cited) <= sections, {n: f for n, f in cited.items() if n not in sections}
