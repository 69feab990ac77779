"""User pages say what a user needs: no dates, no issue numbers and no machine paths.  (The
research notes under doc/notes/ are the log, and keep them.)"""
import re

import pytest

from conftest import REPO

USER_PAGES = sorted([REPO / "README.md", *REPO.glob("doc/*.md"), *REPO.glob("doc/*.rst"),
                     *REPO.glob("doc/guide/*.md"), *REPO.glob("examples/*/README.md"),
                     REPO / "python" / "spam_analysis" / "README.md"])
MONTH = r"(Jan|Feb|Mar|Apr|May|Jun|Jul|Aug|Sep|Oct|Nov|Dec)[a-z]*\.?"
FORBIDDEN = {
    "date": re.compile(rf"\b[0-9]{{1,2}} {MONTH} (19|20)[0-9]{{2}}\b|\b{MONTH} [0-9]{{1,2}}, 20[0-9]{{2}}\b"
                       r"|\b20[0-9]{2}-[01][0-9]-[0-3][0-9]\b"),
    "issue number": re.compile(r"\b[Ii]ssues? #?[0-9]+|(?<![&\w])#[0-9]+\b"),
    "machine path": re.compile(r"(?<![\w.])/(work|root|home|tmp/pytest)/"),
}


def offending_lines(text, pattern):
    return [f"{n}: {line.strip()}" for n, line in enumerate(text.splitlines(), 1)
            if pattern.search(line)]


@pytest.mark.parametrize("page", USER_PAGES, ids=lambda p: str(p.relative_to(REPO)))
def test_user_page_has_no_dates_issue_numbers_or_machine_paths(page):
    if not page.exists():
        pytest.skip("no such page")
    text = page.read_text()
    found = {what: offending_lines(text, pattern) for what, pattern in FORBIDDEN.items()}
    assert not any(found.values()), found


def test_the_patterns_catch_what_they_are_for():
    assert FORBIDDEN["date"].search("run on 12 Dec 2026 on two cores")
    assert FORBIDDEN["date"].search("(17 December 2026)")
    assert FORBIDDEN["issue number"].search("the fig6 group (issue 11)")
    assert FORBIDDEN["issue number"].search("see #12")
    assert FORBIDDEN["machine path"].search("cd /work/main/python")
    assert not FORBIDDEN["date"].search("Phys. Rev. E 62, 4968 (2000)")
    assert not FORBIDDEN["issue number"].search("LAMMPS 4Feb2025, Eq. (12), colour #ff0000")
