"""Install bt_disasm as a user does: build the sdist and, from it, the wheel; install the wheel into a fresh
virtualenv (no site packages of ours, dependencies resolved by pip as for anyone); then, from an empty
folder, validate the shipped tree and run a short episode. Slow (about a minute, mostly installing torch),
and CI runs it (``make test`` runs every test)."""

import os
import subprocess
import sys
import tarfile
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
DATA = {"trees": "bt_disasm/data/trees", "assets": "bt_disasm/data/assets"}
TORCH = "torch==2.13.0"  # the project's pin; installed first as `make install` does (CPU build from local disk)


def _run(cmd: list[str], cwd: Path, timeout: float = 600) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    done = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout, env=env)
    assert done.returncode in (0, 1), f"{' '.join(cmd)} -> {done.returncode}\n{done.stdout[-2000:]}\n{done.stderr[-4000:]}"
    return done


def _shipped_files() -> set[str]:
    out = set()
    for folder, installed in DATA.items():
        for path in (REPO / folder).rglob("*"):
            if path.is_file() and "__pycache__" not in path.parts:
                out.add(f"{installed}/{path.relative_to(REPO / folder).as_posix()}")
    return out


@pytest.mark.slow
def test_wheel_from_sdist_installs_and_runs_from_any_folder(tmp_path):
    dist = tmp_path / "dist"
    _run([sys.executable, "-m", "build", "--outdir", str(dist), str(REPO)], cwd=tmp_path)
    wheel = next(dist.glob("*.whl"))
    sdist = next(dist.glob("*.tar.gz"))
    shipped = _shipped_files()
    assert shipped >= {"bt_disasm/data/trees/disassembly.yaml", "bt_disasm/data/assets/models/segnet_rgbd.pt"}
    in_wheel = set(zipfile.ZipFile(wheel).namelist())
    assert shipped <= in_wheel, f"missing from the wheel: {sorted(shipped - in_wheel)}"
    with tarfile.open(sdist) as tar:
        in_sdist = {name.split("/", 1)[1] for name in tar.getnames() if "/" in name}
    for folder in DATA:
        assert {p.relative_to(REPO).as_posix() for p in (REPO / folder).rglob("*") if p.is_file()
                and "__pycache__" not in p.parts} <= in_sdist, f"the sdist lacks files of {folder}/"

    direct = tmp_path / "direct"  # what `pip install .` builds: a wheel straight from the source tree
    _run([sys.executable, "-m", "build", "--wheel", "--outdir", str(direct), str(REPO)], cwd=tmp_path)
    missing = shipped - set(zipfile.ZipFile(next(direct.glob("*.whl"))).namelist())
    assert not missing, f"missing from the wheel built from the tree: {sorted(missing)}"

    venv = tmp_path / "venv"
    _run([sys.executable, "-m", "venv", str(venv)], cwd=tmp_path)
    # --no-compile: pip's byte-compiling of every installed module (torch's thousands) was over half of this test;
    # Python compiles what it imports anyway
    pip = [str(venv / "bin" / "python"), "-m", "pip", "install", "--quiet", "--no-compile", "--disable-pip-version-check"]
    _run([*pip, TORCH], cwd=tmp_path, timeout=900)
    _run([*pip, str(wheel)], cwd=tmp_path, timeout=900)

    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    exe = str(venv / "bin" / "bt-disasm")
    done = _run([exe, "validate", "disassembly"], cwd=elsewhere)
    assert done.returncode == 0 and "ok (tree 'Disassembly'" in done.stdout
    assert "site-packages/bt_disasm/data/trees/disassembly.yaml" in done.stdout  # the installed copy
    assert done.stderr == "", done.stderr  # no pybullet banner, no warnings
    done = _run([exe, "run", "--time-limit", "3", "--no-rrd", "--quiet", "--report", "r.json"], cwd=elsewhere)
    assert (elsewhere / "r.json").is_file() and done.stderr == "", done.stderr
    done = _run([exe, "run", "--perception", "learned", "--time-limit", "0.5", "--no-rrd", "--quiet",
                 "--report", "learned.json"], cwd=elsewhere)  # the shipped weights are found too
    assert (elsewhere / "learned.json").is_file(), done.stderr
    done = _run([str(venv / "bin" / "python"), "-m", "bt_disasm", "--version"], cwd=elsewhere)
    assert done.stdout.startswith("bt-disasm ")
