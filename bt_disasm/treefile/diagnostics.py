"""Error reporting for tree files: every user mistake becomes a :class:`Diagnostic`.

Problems are collected rather than raised one at a time, so that a user fixing a tree file sees all of
them in one go, each pointing at the file, line and column of the offending node or attribute.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable
from dataclasses import dataclass


@dataclass(frozen=True)
class Location:
    """A position in a source file; line and column are 1-based, as editors show them."""

    file: str
    line: int
    col: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.col}"


@dataclass(frozen=True)
class Diagnostic:
    """One problem in a tree file, printed like a compiler error so editors can jump to it."""

    file: str
    line: int
    col: int
    message: str
    hint: str = ""
    severity: str = "error"  # or "warning": printed, never refused (what may go wrong, not what cannot work)

    @classmethod
    def at(cls, loc: Location, message: str, hint: str = "", severity: str = "error") -> Diagnostic:
        """Build a diagnostic at *loc*."""
        return cls(loc.file, loc.line, loc.col, message, hint, severity)

    def __str__(self) -> str:
        text = f"{self.file}:{self.line}:{self.col}: {self.severity}: {self.message}"
        if self.hint:
            text += f" (hint: {self.hint})"
        return text


class TreeFileError(Exception):
    """Raised for every mistake in a tree file; ``errors`` holds all problems found, not just the first."""

    def __init__(self, errors: Iterable[Diagnostic]) -> None:
        self.errors: list[Diagnostic] = sorted_diagnostics(errors)
        count = len(self.errors)
        header = f"{count} error{'s' if count != 1 else ''} in tree file"
        super().__init__("\n".join([header, *(str(e) for e in self.errors)]))

    def __reduce__(self):  # rebuilt from the diagnostics: an episode that fails in a worker process reaches the parent whole
        return type(self), (self.errors,)


def sorted_diagnostics(errors: Iterable[Diagnostic]) -> list[Diagnostic]:
    """Order diagnostics by position and drop exact duplicates (one mistake can be reached twice)."""
    unique = dict.fromkeys(errors)
    return sorted(unique, key=lambda d: (d.file, d.line, d.col, d.message))


def did_you_mean(word: str, candidates: Iterable[str]) -> str:
    """Return a ``did you mean ...?`` hint for a misspelt name, or ``""`` when nothing is close."""
    pool = sorted(set(candidates))
    # Case-insensitive first: `sequence` vs `Sequence` is the commonest slip.
    lowered = {c.lower(): c for c in pool}
    if word.lower() in lowered and lowered[word.lower()] != word:
        return f"did you mean '{lowered[word.lower()]}'?"
    matches = difflib.get_close_matches(word, pool, n=3, cutoff=0.6)
    if not matches:
        by_lower = difflib.get_close_matches(word.lower(), list(lowered), n=3, cutoff=0.6)
        matches = [lowered[m] for m in by_lower]
    if not matches:
        return ""
    return "did you mean " + " or ".join(f"'{m}'" for m in matches) + "?"
