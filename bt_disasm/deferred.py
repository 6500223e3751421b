"""Deferred imports: let a third-party import name modules it only uses later, if ever, without paying for them.

Why: ``import toppra`` imports ``matplotlib.pyplot`` (for plotting helpers we never call), about 0.4 s of a
0.8 s import, in every episode that times a blended move. Within ``deferred_imports("matplotlib.pyplot")`` such
an import binds a stand-in module instead; the stand-in imports the real module at its first attribute access
and forwards to it, so code that does use it still works. The stand-ins leave ``sys.modules`` when the block
ends: any later ``import matplotlib.pyplot`` (the Gantt chart, the bench plots) gets the real module.

``importlib.util.LazyLoader`` cannot do this: the next ``import`` statement of the module reads its
``__spec__``, and any attribute read makes a LazyLoader module load.
"""

from __future__ import annotations

import contextlib
import importlib
import sys
import types
from collections.abc import Iterator


class _Deferred(types.ModuleType):
    """Stands in for module ``__name__`` until an attribute of it is read."""

    def __getattr__(self, attr: str):
        sub = sys.modules.get(f"{self.__name__}.{attr}")
        if isinstance(sub, _Deferred):  # ``import pkg.sub`` with both deferred reads pkg.sub
            return sub
        return getattr(self._real(), attr)

    def _real(self) -> types.ModuleType:
        real = self.__dict__.get("_deferred_real")
        if real is None:
            if sys.modules.get(self.__name__) is self:
                del sys.modules[self.__name__]
            real = importlib.import_module(self.__name__)
            self.__dict__["_deferred_real"] = real
        return real


@contextlib.contextmanager
def deferred_imports(*names: str) -> Iterator[None]:
    """Within the block, an ``import`` of one of ``names`` that is not imported yet binds a stand-in."""
    placed = []
    for name in names:
        if name not in sys.modules:
            m = _Deferred(name)
            m.__spec__ = None  # the import statement reads it (is the module still initialising?)
            sys.modules[name] = m
            placed.append((name, m))
    try:
        yield
    finally:
        for name, m in placed:
            if sys.modules.get(name) is m:
                del sys.modules[name]
