"""The bench's engines: the same episodes give the same per-episode results on the local pool and on Ray."""

from __future__ import annotations

import pytest

from bt_disasm.bench import Config, episode_fingerprint, run_bench, write_csv
from bt_disasm.engines import EngineError, ray_available, run_tasks

TINY = dict(
    seeds=[0, 1],
    speeds=[1.0],
    jobs=2,
    planner=None,
    configs=(Config("concurrent, 1 robot", "disassembly", "ur10_x1"),),
    perception="oracle",
    packs=["generated:31"],  # 4 objects: a few seconds per episode
)


@pytest.fixture(scope="module")
def local_results():
    return run_bench(**TINY, engine="local")


def test_local_pool_runs_every_episode_in_task_order(local_results, tmp_path):
    assert [r["seed"] for r in local_results] == [0, 1]
    assert all(r["removed"] == r["total"] == 4 for r in local_results)
    csv = tmp_path / "runs.csv"
    write_csv(local_results, csv)
    lines = csv.read_text().splitlines()
    assert lines[0].startswith("label,tree,cell,pack,seed,planner")
    assert len(lines) == 3 and ",generated:31,0," in lines[1] and ",generated:31,1," in lines[2]


@pytest.mark.skipif(not ray_available(), reason="Ray is an optional extra (pip install 'bt_disasm[ray]')")
def test_ray_gives_the_local_pools_results(local_results):
    ray_results = run_bench(**TINY, engine="ray")
    assert [r["seed"] for r in ray_results] == [0, 1]
    for a, b in zip(local_results, ray_results):
        assert episode_fingerprint(a) == episode_fingerprint(b)


def test_unknown_engine_and_missing_ray_are_clear_errors(monkeypatch):
    with pytest.raises(EngineError, match="unknown engine 'spark'"):
        run_tasks(len, [("x",)], engine="spark")
    import builtins

    real_import = builtins.__import__

    def no_ray(name, *a, **k):
        if name == "ray":
            raise ImportError("no ray here")
        return real_import(name, *a, **k)

    monkeypatch.setattr(builtins, "__import__", no_ray)
    with pytest.raises(EngineError, match=r"pip install 'bt_disasm\[ray\]'"):
        run_tasks(len, [("x",)], engine="ray")


def test_bench_address_without_the_ray_engine_is_a_usage_error(capsys):
    from bt_disasm.cli import main

    assert main(["bench", "--address", "auto", "--seeds", "1"]) == 2
    assert "--address needs --engine ray" in capsys.readouterr().err
