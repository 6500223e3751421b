"""Find shipped trees and assets, in a source checkout or after a normal install.

Why: ``trees/`` and ``assets/`` are top-level folders (fixed by the project's layout) but are installed as the
data packages ``bt_disasm.data.trees`` and ``bt_disasm.data.assets``; callers should not care which. In a
checkout (editable install or not) the folders beside the package are used; otherwise the files are found
through ``importlib.resources`` from the *regular* package ``bt_disasm`` (the data folders themselves are
namespace packages, whose ``files()`` is a ``MultiplexedPath`` that is not a filesystem path). PyBullet, torch
and the tree loader need real paths, so a resource that is not a file on disk (a zipped install) is extracted
once with ``as_file`` and kept for the life of the process.
"""

from __future__ import annotations

import atexit
import contextlib
from importlib import resources
from importlib.resources.abc import Traversable
from pathlib import Path

_REPO = Path(__file__).resolve().parent.parent
_EXTRACTED = contextlib.ExitStack()
atexit.register(_EXTRACTED.close)


def shipped(folder: str) -> Traversable:
    """The shipped ``trees`` or ``assets`` folder as a Traversable (a Path in a checkout or an unzipped install)."""
    if folder not in ("trees", "assets"):
        raise ValueError(f"no shipped folder '{folder}' (there are: trees, assets)")
    local = _REPO / folder
    if local.is_dir() and (_REPO / "pyproject.toml").is_file():
        return local
    return resources.files("bt_disasm").joinpath("data", folder)


def _real_path(item: Traversable) -> Path:
    """A filesystem path for *item*: itself when it is one, else a temporary copy that lives until exit."""
    if isinstance(item, Path):
        return item
    return Path(_EXTRACTED.enter_context(resources.as_file(item)))


def _join(base: Traversable, relative: str) -> Traversable:
    return base.joinpath(*Path(relative).parts)


def asset_path(relative: str) -> Path:
    """Path of a file under ``assets/`` (e.g. ``urdf/ur10_vg10.urdf``)."""
    return _real_path(_join(shipped("assets"), relative))


def tree_path(relative: str) -> Path:
    """Path of a file under ``trees/``."""
    return _real_path(_join(shipped("trees"), relative))


def shipped_names(kind: str) -> list[str]:
    """Names (file stems) of the shipped ``cells``, ``packs`` or ``trees``."""
    return sorted(Path(x.name).stem for x in _folder(kind).iterdir()
                  if x.is_file() and x.name.endswith((".yaml", ".xml")))


def _folder(kind: str) -> Traversable:
    if kind == "trees":
        return shipped("trees")
    if kind in ("cells", "packs"):
        return shipped("assets").joinpath(kind)
    raise ValueError(f"unknown kind '{kind}' (cells, packs or trees)")


def resolve_named(value: str | Path, kind: str) -> Path:
    """A user's ``--cell/--pack/TREE`` value: an existing path, or the name of a shipped file.

    ``kind`` is ``cells``, ``packs`` or ``trees``. Raises FileNotFoundError listing what is shipped.
    """
    p = Path(value)
    if p.is_file():
        return p
    base = _folder(kind)
    for name in (p.name, f"{p.name}.yaml", f"{p.name}.xml"):
        cand = base.joinpath(name)
        if cand.is_file():
            return _real_path(cand)
    raise FileNotFoundError(
        f"no {kind[:-1]} file or shipped name '{value}' (shipped: {', '.join(shipped_names(kind)) or 'none'})")
