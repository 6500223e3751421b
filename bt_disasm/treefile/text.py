"""Reading any input file (tree, cell, pack) as UTF-8 text, with the position of the first byte that is not.

Why: ``read_text(encoding="utf-8")`` fails with a byte offset and no line, and a binary file given by mistake
should be named at the line a user can open, like every other error in an input file.
"""

from __future__ import annotations

from pathlib import Path

from .diagnostics import Location


class SourceDecodeError(ValueError):
    """A file is not UTF-8; ``location`` is the first bad byte."""

    def __init__(self, location: Location, reason: str) -> None:
        self.location, self.reason = location, reason
        super().__init__(f"{location}: {reason}")


def decode_utf8(data: bytes, name: str) -> str:
    """The text of a file's bytes; raises :class:`SourceDecodeError` at the line and column of the first bad byte."""
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        head = data[: e.start]
        line = head.count(b"\n") + 1
        col = len(head[head.rfind(b"\n") + 1 :].decode("utf-8", "replace")) + 1
        reason = f"the file is not UTF-8 text: byte 0x{data[e.start]:02X} cannot be decoded ({e.reason})"
        raise SourceDecodeError(Location(name, line, col), reason) from None


def read_text(path: Path | str, name: str | None = None) -> str:
    """A file's text as UTF-8; OSError and :class:`SourceDecodeError` for files that cannot be used."""
    return decode_utf8(Path(path).read_bytes(), name or str(path))
