"""Deferred imports: the stand-in binds without importing, imports at first use, and leaves sys.modules."""

import subprocess
import sys
import textwrap


def _run(code: str) -> str:
    done = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, check=True)
    return done.stdout.strip()


def test_deferred_module_is_not_imported_until_used():
    out = _run(
        """
        import sys
        from bt_disasm.deferred import deferred_imports
        with deferred_imports("json", "email.mime"):
            import json
            import email.mime as em
            assert "json" in sys.modules and type(json).__name__ == "_Deferred"
        print("json" in sys.modules, "email.mime" in sys.modules)
        print(json.dumps([1, 2]), type(em.__path__).__name__ != "", "json" in sys.modules)
        import json as again
        print(type(again).__name__, again.dumps is json.dumps)
        """
    )
    assert out.splitlines() == ["False False", "[1, 2] True True", "module True"]


def test_toppra_import_leaves_matplotlib_unimported_and_usable():
    out = _run(
        """
        import sys
        from bt_disasm.planning.trajectory import _toppra
        _toppra()
        print("matplotlib" in sys.modules, "matplotlib.pyplot" in sys.modules)
        import toppra.algorithm.algorithm as alg
        import matplotlib.pyplot as plt
        print(alg.plt.plot is plt.plot)
        """
    )
    assert out.splitlines() == ["False False", "True"]


def test_already_imported_modules_are_left_alone():
    out = _run(
        """
        import json, sys
        from bt_disasm.deferred import deferred_imports
        with deferred_imports("json"):
            import json as j
        print(j is sys.modules["json"], type(j).__name__)
        """
    )
    assert out == "True module"
