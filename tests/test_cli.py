"""The command line as a user meets it: a version, ``python -m bt_disasm``, documented exit statuses, and
nothing on stderr that the user did not ask for (PyBullet's banner included)."""

import subprocess
import sys
from pathlib import Path

import pytest

import bt_disasm
from bt_disasm.cli import main

REPO = Path(__file__).resolve().parents[1]


def test_version(capsys):
    with pytest.raises(SystemExit) as e:
        main(["--version"])
    assert e.value.code == 0
    assert capsys.readouterr().out.strip() == f"bt-disasm {bt_disasm.__version__}"


@pytest.mark.parametrize("argv", [["--help"], ["run", "--help"]], ids=["bt-disasm", "run"])
def test_help_documents_the_exit_statuses(argv, capsys):
    with pytest.raises(SystemExit):
        main(argv)
    out = capsys.readouterr().out
    assert "exit status:" in out
    for code in ("0 ", "1 ", "2 ", "130"):
        assert f"\n  {code}" in out


def test_python_dash_m_is_the_same_command_and_stderr_stays_clean(tmp_path):
    done = subprocess.run([sys.executable, "-m", "bt_disasm", "validate", "disassembly", str(tmp_path / "no.yaml")],
                          cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert done.returncode == 2  # the second file does not exist
    assert "disassembly.yaml: ok" in done.stdout
    assert "pybullet build time" not in done.stderr + done.stdout
    missing = tmp_path / "no.yaml"
    assert f"{missing}:1:1: error: cannot read '{missing}': No such file or directory" in done.stdout + done.stderr


def test_importing_pybullet_through_bt_disasm_prints_nothing():
    code = "import bt_disasm.sim.world, pybullet; print('done')"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and done.stdout == "done\n" and done.stderr == ""
