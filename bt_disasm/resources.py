"""Find shipped trees and assets, in a source checkout or after a normal install.

Why: ``trees/`` and ``assets/`` are top-level folders (fixed by the project's layout) but are installed as the
data packages ``bt_disasm.data.trees`` and ``bt_disasm.data.assets``; callers should not care which.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

_REPO = Path(__file__).resolve().parent.parent


def _root(folder: str) -> Path:
    local = _REPO / folder
    if local.is_dir():
        return local
    return Path(str(resources.files(f"bt_disasm.data.{folder}")))


def asset_path(relative: str) -> Path:
    """Path of a file under ``assets/``."""
    return _root("assets") / relative


def tree_path(relative: str) -> Path:
    """Path of a file under ``trees/``."""
    return _root("trees") / relative


def resolve_named(value: str | Path, kind: str) -> Path:
    """A user's ``--cell/--pack/TREE`` value: an existing path, or the name of a shipped file.

    ``kind`` is ``cells``, ``packs`` or ``trees``. Raises FileNotFoundError listing what is shipped.
    """
    p = Path(value)
    if p.is_file():
        return p
    base = _root("trees") if kind == "trees" else _root("assets") / kind
    for cand in (base / p.name, base / f"{p.name}.yaml", base / f"{p.name}.xml"):
        if cand.is_file():
            return cand
    shipped = sorted(x.stem for x in base.glob("*.yaml"))
    raise FileNotFoundError(f"no {kind[:-1]} file or shipped name '{value}' (shipped: {', '.join(shipped)})")
