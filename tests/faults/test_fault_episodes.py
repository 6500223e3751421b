"""Faults in whole episodes (oracle perception, small generated packs): the worker tree recovers grasp failures
and slips, a robot that goes down leaves its work to the others, and the report says what was injected, when,
and whether it was recovered."""

from pathlib import Path

from bt_disasm.cli import main
from bt_disasm.executor import RunOptions, run_episode
from bt_disasm.faults import robots_down

# small packs of generator version 1 (the numbers below are theirs), kept as files: tests/data/v1packs
V1 = {s: str(Path(__file__).resolve().parents[1] / "data" / "v1packs" / f"generated_v1_{s}.yaml") for s in (0, 1, 5, 8)}


def _run(**kw) -> dict:
    kw.setdefault("seed", 0)
    return run_episode(RunOptions(cell=kw.pop("cell", "ur10_x2"), perception="oracle", time_limit_s=300.0, **kw))


def test_grasp_failures_are_regrasped_and_every_object_reaches_its_bin():
    r = _run(pack=V1[0], faults="grasp=0.5")
    assert r["removed"] == r["in_correct_bin"] == r["total"] == 8 and r["collisions"] == 0
    grasps = [f for f in r["faults"]["injected"] if f["kind"] == "grasp"]
    assert len(grasps) >= 2 and all(f["outcome"] == "recovered" and f["object"] and f["t"] > 0 for f in grasps)
    assert r["faults"]["summary"]["grasp"] == {"injected": len(grasps), "recovered": len(grasps)}
    assert r["faults"]["spec"] == "grasp=0.5"
    assert any("the vacuum did not seal" in text for _, _, text in r["events"])


def test_an_object_that_slipped_off_is_found_where_it_fell_and_put_away():
    r = _run(pack=V1[5], faults="slip=0.5")
    slips = [f for f in r["faults"]["injected"] if f["kind"] == "slip"]
    assert slips and all(f["outcome"] == "recovered" for f in slips)
    assert r["removed"] == r["in_correct_bin"] == r["total"] and r["collisions"] == 0


def test_a_robot_down_early_leaves_everything_to_the_other():
    r = _run(pack=V1[0], faults="robot_down=ur10_2@2")
    assert robots_down(r) == {"ur10_2"}
    assert r["removed"] == r["in_correct_bin"] == r["total"] and r["collisions"] == 0
    assert r["robots"]["ur10_1"]["objects"] == r["total"]
    (down,) = r["faults"]["injected"]
    assert down["kind"] == "robot_down" and down["outcome"] == "recovered" and 2.0 <= down["t"] < 2.1


def test_what_only_the_downed_robot_could_take_is_named_and_the_run_ends():
    # in the three-robot cell only ur10_2 has a bin for the cover, which covers everything else
    r = _run(cell="ur10_x3", pack=V1[1], faults="robot_down=ur10_2@0")
    assert r["removed"] == 0 and r["sim_time_s"] < 5.0  # nothing the others can do: no wait to the stall watchdog
    assert r["faults"]["only_down_robots_can_take"] == ["Battery_Top"]
    assert set(r["faults"]["under_what_down_robots_left"]) == {o["name"] for o in r["objects"]} - {"Battery_Top"}
    (down,) = r["faults"]["injected"]
    # the others did all they could: nothing but what lies under the cover is left
    assert down["outcome"] == "recovered" and "only ur10_2 could take Battery_Top; under those: " in down["detail"]


def test_a_robot_going_down_over_the_pack_keeps_what_would_land_on_it():
    # ur10_2 goes down carrying Plate_1 over a leaf-cell stack: dropped there it would lie tilted on the stack,
    # where no cup can take it again (the other robot came down on it: a collision, a wrong bin, a stall)
    r = _run(pack=V1[8], faults="robot_down=ur10_2@7")
    (down,) = r["faults"]["injected"]
    assert "still holding Plate_1" in down["detail"] and down["outcome"] == "recovered"
    assert r["faults"]["only_down_robots_can_take"] == ["Plate_1"]
    assert r["collisions"] == 0 and r["stall"] is None  # the others finish, then the run ends: no wait for the plate
    assert r["in_correct_bin"] == r["total"] - 1
    (plate,) = [o for o in r["objects"] if not o["in_correct_bin"]]
    assert plate["name"] == "Plate_1" and plate["reason"] == "held" and plate["held_by"] == "ur10_2"


def test_without_faults_the_report_has_an_empty_faults_block():
    r = _run(pack=V1[1])
    assert r["faults"]["spec"] is None and r["faults"]["injected"] == [] and robots_down(r) == set()


def test_bad_faults_are_refused_before_the_run(capsys, tmp_path):
    report = tmp_path / "r.json"
    assert main(["run", "--faults", "grsp=0.1", "--no-rrd", "--report", str(report)]) == 2
    assert "did you mean 'grasp'" in capsys.readouterr().err
    assert main(["run", "--faults", "robot_down=ur10_3@5", "--no-rrd", "--report", str(report)]) == 2
    assert "'ur10_3', which is not in cell ur10_x2" in capsys.readouterr().err
    assert not report.exists()


def test_the_recording_shows_every_fault(tmp_path):
    from rerun.chunk import RrdReader

    rrd = tmp_path / "r.rrd"
    r = _run(pack=V1[1], faults="grasp=0.5", rrd=rrd)
    texts = []
    for ch in RrdReader(str(rrd)).stream().filter(content="/log/faults", has_timeline="sim_time"):
        rb = ch.to_record_batch()
        col = [c for c in rb.schema.names if c.endswith("TextLog:text")][0]
        texts += [str(x) for x in rb.column(col).to_pylist()]
    assert r["faults"]["injected"] and len(texts) == len(r["faults"]["injected"])
    assert all("fault: grasp" in t for t in texts)


def test_a_screw_a_downed_robot_holds_stays_on_its_cup_and_its_cable_is_taken():
    # generated:5 seed 2: ur10_2 goes down at 25.8 s with Screw_3 (one of three that fasten Cable_2) on its cup,
    # over the pack, where a slip would land on what lies below: the cup keeps it. Before a screw once taken out
    # stayed out, the cable it held stayed fastened and ur10_1 tried it until the stall watchdog. (Over a bin of
    # another class the cup keeps what it holds too: tests/faults/test_runtime.py.)
    r = _run(pack="generated:5", seed=2, faults="robot_down=ur10_2@0-60")
    assert r["stall"] is None and r["collisions"] == 0
    assert r["faults"]["dropped_outside_tray"] == [] and r["faults"]["only_down_robots_can_take"] == ["Screw_3"]
    reasons = {o["name"]: (o["reason"], o["held_by"]) for o in r["objects"] if o["reason"] is not None}
    assert reasons == {"Screw_3": ("held", "ur10_2")}  # the cable it held is in its bin
    assert not any(o["bin"] and not o["in_correct_bin"] for o in r["objects"])  # nothing in a wrong bin
    (down,) = r["faults"]["injected"]
    assert down["outcome"] == "recovered" and "still holding Screw_3" in down["detail"]
