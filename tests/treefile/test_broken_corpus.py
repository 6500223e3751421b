"""The corpus of broken tree files under broken/: one file per kind of mistake, YAML and XML.

Each file says what it expects, next to the mistake: a comment ``# error: FRAGMENT`` (YAML) or
``<!-- error: FRAGMENT -->`` (XML) at the end of the offending line, or ``error-at: [FILE:]LINE: FRAGMENT``
anywhere for a problem reported on another line or in an included file (FILE relative to broken/).
The diagnostics must match the expectations one to one: the exact line, the fragment in the printed
message (``FILE:LINE:COL: error: message (hint: ...)``), nothing missing and nothing extra.
"""

import re
from dataclasses import dataclass
from pathlib import Path

import pytest

from bt_disasm.treefile import Diagnostic, TreeFileError, parse_tree_file, validate
from bt_disasm.treefile.plugins import extended_registry

BROKEN = Path(__file__).with_name("broken")
CASES = sorted(p for p in BROKEN.iterdir() if p.suffix in (".yaml", ".xml"))
ROBOTS = ["ur10_1", "ur10_2"]
INLINE = re.compile(r"(?:#|<!--)\s*error:\s*(.+?)\s*(?:-->)?\s*$")
ELSEWHERE = re.compile(r"(?:#|<!--)\s*error-at:\s*(?:(\S+?):)?(\d+):\s*(.+?)\s*(?:-->)?\s*$")


@dataclass(frozen=True)
class Expected:
    file: Path
    line: int
    fragment: str

    def matches(self, d: Diagnostic) -> bool:
        return Path(d.file).resolve() == self.file.resolve() and d.line == self.line and self.fragment in str(d)


def expectations(path: Path) -> list[Expected]:
    found = []
    for number, line in enumerate(path.read_text().splitlines(), start=1):
        if m := ELSEWHERE.search(line):
            target = BROKEN / m.group(1) if m.group(1) else path
            found.append(Expected(target, int(m.group(2)), m.group(3)))
        elif m := INLINE.search(line):
            found.append(Expected(path, number, m.group(1)))
    return found


def diagnostics(path: Path) -> list[Diagnostic]:
    try:
        doc = parse_tree_file(path, ROBOTS)
    except TreeFileError as e:
        return e.errors
    return validate(doc, extended_registry(entry_points=False))


def test_corpus_is_big_and_covers_both_formats():
    assert len(CASES) >= 30
    assert sum(p.suffix == ".xml" for p in CASES) >= 10
    assert all(expectations(p) for p in CASES), [p.name for p in CASES if not expectations(p)]


@pytest.mark.parametrize("path", CASES, ids=lambda p: p.name)
def test_broken_file_reports_exactly_its_mistakes(path, monkeypatch):
    monkeypatch.chdir(BROKEN)  # relative paths, as a user would type them, appear in the messages
    expected = expectations(path)
    got = diagnostics(Path(path.name))
    shown = "\n".join(map(str, got))
    for e in expected:
        assert any(e.matches(d) for d in got), f"missing {e.file.name}:{e.line}: {e.fragment!r}; got:\n{shown}"
    extra = [d for d in got if not any(e.matches(d) for e in expected)]
    assert not extra, "unexpected diagnostics:\n" + "\n".join(map(str, extra))
    assert all(d.line >= 1 and d.col >= 1 for d in got)
