"""``run --gantt``: the activity spans of a real episode tile each robot's sim time, and the picture is drawn."""

from __future__ import annotations

import json

import pytest

from bt_disasm.activity import KINDS
from bt_disasm.cli import main


@pytest.fixture(scope="module")
def episode(tmp_path_factory):
    d = tmp_path_factory.mktemp("gantt")
    code = main(["run", "--cell", "ur10_x2", "--pack", "generated:31", "--perception", "oracle", "--no-rrd", "--quiet",
                 "--report", str(d / "r.json"), "--gantt", str(d / "g.png")])
    assert code == 0
    return json.loads((d / "r.json").read_text()), d / "g.png"


def test_spans_tile_each_robots_time_without_gaps_or_overlaps(episode):
    report, _ = episode
    spans = report["activity"]
    assert {s["kind"] for s in spans} <= set(KINDS)
    for robot in report["robots"]:
        timed = sorted((s for s in spans if s["robot"] == robot and s["kind"] not in ("perceive", "plan")), key=lambda s: s["t0"])
        assert timed[0]["t0"] == 0.0
        for a, b in zip(timed, timed[1:]):
            assert abs(a["t1"] - b["t0"]) < 1e-6, (a, b)
        assert abs(timed[-1]["t1"] - report["sim_time_s"]) < 0.05
        # every object this robot removed shows up by name in its spans
        mine = {o["name"] for o in report["objects"] if o["robot"] == robot and o["t_drop"] is not None}
        assert mine <= {s["object"] for s in timed}
        assert any(s["kind"] == "perceive" and s["wall_s"] > 0 for s in spans if s["robot"] == robot) or not mine
    moved = sum(v["move"] + v["grasp"] for v in report["activity_s"].values())
    busy = sum(v["busy_s"] for v in report["robots"].values())
    assert abs(moved - busy) <= 0.1 * busy  # the executor's own busy time agrees with the moving spans


def test_wall_breakdown_adds_up(episode):
    report, _ = episode
    wb = report["wall_breakdown_s"]
    parts = sum(wb[k] for k in ("startup", "tree", "planning", "perception", "physics", "recording", "other"))
    assert abs(parts - wb["total"]) < 0.05
    assert wb["planning"] > 0 and wb["physics"] > 0 and wb["perception"] > 0


def test_the_picture_is_a_png(episode):
    _, png = episode
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000


def test_charged_compute_delays_the_moves_and_is_reported():
    from bt_disasm.executor import RunOptions, run_episode

    opts = dict(cell="ur10_x1", pack="generated:31", perception="oracle", seed=0)
    free = run_episode(RunOptions(**opts))
    charged = run_episode(RunOptions(**opts, charge_compute=True))
    assert free["charge_compute"] is False and "compute_charged_s" not in free
    assert charged["removed"] == charged["total"]
    spent = charged["compute_charged_s"]["ur10_1"]
    assert spent > 0
    # every look and plan made at rest delays the next move; compute hidden behind a move does not
    assert free["makespan_s"] < charged["makespan_s"] <= free["makespan_s"] + spent + 1.0
    assert any(s["kind"] == "plan" and s["t1"] > s["t0"] for s in charged["activity"])
