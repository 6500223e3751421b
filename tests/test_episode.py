"""One full default episode end to end: every object removed into the bin of its class, both robots work,
no collision, and the recording reads back with poses, camera images and tree status changes."""

import json

import numpy as np
import pytest
from rerun.chunk import RrdReader

from bt_disasm.cli import main
from bt_disasm.sim.world import load_arm  # noqa: F401  (import check for the sim package)

REQUIRED_KEYS = {
    "tree", "cell", "pack", "planner", "seed", "robots", "objects", "removed", "total", "makespan_s",
    "collisions", "min_separation_m", "wall_time_s", "planning",
}


@pytest.fixture(scope="module")
def episode(tmp_path_factory):
    d = tmp_path_factory.mktemp("run")
    code = main(["run", "--seed", "0", "--report", str(d / "r.json"), "--rrd", str(d / "r.rrd"), "--quiet"])
    return code, json.loads((d / "r.json").read_text()), d / "r.rrd"


def test_default_episode_removes_everything_safely(episode):
    code, r, _ = episode
    assert code == 0
    assert REQUIRED_KEYS <= set(r)
    assert r["total"] == 24 and r["removed"] == 24
    assert r["in_correct_bin"] == 24, [o["name"] for o in r["objects"] if not o["in_correct_bin"]]
    assert r["collisions"] == 0
    assert r["min_separation_m"] >= r["safety_distance_m"]
    assert all(v["objects"] > 0 for v in r["robots"].values()), r["robots"]
    for o in r["objects"]:
        assert {"name", "class", "robot", "t_start", "t_end", "removal_time_s", "path_length_m"} <= set(o)
        assert o["removal_time_s"] > 0 and o["path_length_m"] > 0
    # physical precedence: the cover first, each cable after the screws that hold it, the module after both cables
    order = r["removal_order"]
    assert order[0] == "Battery_Top"
    assert max(order.index("Screw_1"), order.index("Screw_2")) < order.index("Cable_1")
    assert max(order.index("Screw_3"), order.index("Screw_4")) < order.index("Cable_2")
    assert max(order.index("Cable_1"), order.index("Cable_2")) < order.index("Battery_Module")
    assert r["planning"]["queries"] > 0 and r["planning"]["median_ms"] > 0


def test_recording_reads_back(episode):
    _, r, rrd = episode
    reader = RrdReader(str(rrd))
    assert reader.recordings()
    stream = reader.stream()
    links = ["base_link", "shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link", "wrist_2_link", "wrist_3_link", "tool_body", "camera_link"]
    for robot in ("ur10_1", "ur10_2"):
        for link in links:
            chunks = list(reader.stream().filter(content=f"/world/robots/{robot}/{link}", has_timeline="sim_time"))
            rows = sum(ch.to_record_batch().num_rows for ch in chunks)
            assert rows > 100, f"{robot}/{link}: {rows} pose rows"
            cols = chunks[0].to_record_batch().schema.names
            assert any("Transform3D" in c for c in cols), cols
        images = list(reader.stream().filter(content=f"/world/cameras/{robot}/image/rgb", has_timeline="sim_time"))
        assert sum(ch.to_record_batch().num_rows for ch in images) >= 1
    texts = []
    for ch in reader.stream().filter(content="/log/tree", has_timeline="sim_time"):
        rb = ch.to_record_batch()
        col = [c for c in rb.schema.names if c.endswith("TextLog:text")][0]
        texts += [str(x) for x in rb.column(col).to_pylist()]
    assert any("ur10_1/unless_down/until_no_work/cycles/cycle/perceive" in t and "SUCCESS" in t for t in texts), texts[:5]
    assert any("ur10_2" in t and "pick_and_place/drop" in t for t in texts)
    del stream


def _texts(rrd, entity: str) -> list[str]:
    out = []
    for ch in RrdReader(str(rrd)).stream().filter(content=entity, has_timeline="sim_time"):
        rb = ch.to_record_batch()
        col = [c for c in rb.schema.names if c.endswith("TextLog:text")][0]
        for x in rb.column(col).to_pylist():
            out += [str(v) for v in (x if isinstance(x, list) else [x])]
    return out


def test_the_recording_shows_who_reads_and_writes_the_object_list(episode):
    _, _, rrd = episode
    texts = _texts(rrd, "/log/blackboard")
    declared = [t for t in texts if t.startswith("/objects: written by")]
    # RankTargets writes too: it gives back a claim its robot left behind (docs/coordination.md)
    assert declared and all(n in declared[0] for n in ("perceive", "rank", "reserve", "grasp", "drop"))
    assert any(t.startswith("/objects: read by") and "straight_on" in t for t in texts)  # TargetKnown only reads
    assert any("ur10_2" in t and "perceive writes /objects" in t for t in texts)  # each write, as it happens


def test_objects_end_inside_their_bins(episode):
    _, r, _ = episode
    bins = {o["class"] for o in r["objects"]}
    assert bins == {"battery_top", "screw", "cable", "battery_module", "leaf_cell"}
    assert all(o["bin"] is not None and o["in_correct_bin"] for o in r["objects"])
    assert np.isfinite(r["makespan_s"]) and r["makespan_s"] > 0
