"""The paper's sources: every reference is cited and every citation has a reference."""

import re
from pathlib import Path

PAPER = Path(__file__).resolve().parents[1] / "paper"


def test_citations_and_references_match():
    keys = set(re.findall(r"@\w+\{(\w+),", (PAPER / "references.bib").read_text()))
    text = (PAPER / "paper.typ").read_text()
    cited = set(re.findall(r"@([a-z]+\d{4}\w*)", text))
    assert keys and cited == keys
    assert '#bibliography("references.bib"' in text


def test_no_prime_for_an_apostrophe():
    """Typst turns an apostrophe after a digit into a prime (link 1′s)."""
    assert not re.search(r"\d's", (PAPER / "paper.typ").read_text())
