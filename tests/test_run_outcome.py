"""Nothing lost: bad options and output paths refused before the run, Ctrl-C/SIGTERM stop at the next tick with
a report (status INTERRUPTED) and a closed recording, the report written before the recording is closed, and a
verdict (``complete``, a reason per object) that the exit status follows."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from rerun.chunk import RrdReader

from bt_disasm.cli import main
from bt_disasm.config import load_cell, load_pack
from bt_disasm.executor import Episode, RunOptions
from bt_disasm.outcome import REASONS, end_message, object_reasons

QUICK = ["--perception", "oracle", "--quiet"]


@pytest.mark.parametrize("argv, message", [
    (["--velocity-scaling", "0"], "--velocity-scaling should be in (0, 1], got 0"),
    (["--velocity-scaling", "2.0"], "--velocity-scaling should be in (0, 1], got 2"),
    (["--acceleration-scaling", "0"], "--acceleration-scaling should be in (0, 1], got 0"),
    (["--acceleration-scaling", "-1"], "--acceleration-scaling should be in (0, 1], got -1"),
    (["--velocity-scaling", "nan"], "--velocity-scaling should be a finite number, got nan"),
    (["--time-limit", "nan"], "--time-limit should be a finite number, got nan"),
    (["--time-limit", "0"], "--time-limit should be > 0, got 0"),
    (["--time-limit", "-5"], "--time-limit should be > 0, got -5"),
    (["--stall-after", "0"], "--stall-after should be > 0, got 0"),
], ids=lambda v: " ".join(v) if isinstance(v, list) else "")
def test_bad_settings_are_refused_before_the_run(argv, message, tmp_path, capsys):
    report = tmp_path / "r.json"
    t0 = time.perf_counter()
    assert main(["run", *QUICK, "--no-rrd", "--report", str(report), *argv]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert not report.exists() and time.perf_counter() - t0 < 5


def test_output_paths_are_checked_before_the_run(tmp_path, capsys):
    folder = tmp_path / "out"
    folder.mkdir()
    afile = tmp_path / "afile"
    afile.write_text("")
    cases = [
        (["--rrd", str(folder), "--report", str(tmp_path / "r.json")], f"--rrd {folder}: is a folder"),
        (["--no-rrd", "--report", str(folder)], f"--report {folder}: is a folder"),
        (["--no-rrd", "--report", str(afile / "r.json")], f"{afile} is a file, not a folder"),
        (["--rrd", str(afile / "x" / "r.rrd"), "--report", str(tmp_path / "r.json")], f"{afile} is a file, not a folder"),
        (["--rrd", str(tmp_path / "r.json"), "--report", str(tmp_path / "r.json")], "one would overwrite the other"),
    ]
    if os.geteuid() != 0:  # root may write anywhere
        ro = tmp_path / "ro"
        ro.mkdir()
        ro.chmod(0o500)
        cases.append((["--no-rrd", "--report", str(ro / "r.json")], "is not writable"))
    for argv, message in cases:
        assert main(["run", *QUICK, *argv]) == 2, argv
        err = capsys.readouterr().err
        assert message in err and "Traceback" not in err, (argv, err)
    assert not (tmp_path / "r.json").exists()


def test_the_report_says_how_a_run_ended_and_why_each_object_is_left(tmp_path, capsys):
    report = tmp_path / "r.json"
    code = main(["run", "--perception", "oracle", "--no-rrd", "--report", str(report), "--time-limit", "6",
                 "--velocity-scaling", "0.5", "--acceleration-scaling", "0.3"])
    assert code == 1  # unfinished
    out = capsys.readouterr().out
    assert "TIME LIMIT reached at t=6.0 s" in out and "(unfinished; last drop" in out  # said on screen
    r = json.loads(report.read_text())
    assert r["velocity_scaling"] == 0.5 and r["acceleration_scaling"] == 0.3  # 0.3 recorded, nothing replaced
    assert r["end"] == "time limit" and r["time_limit_reached"] and r["complete"] is False
    left = [o for o in r["objects"] if not o["in_correct_bin"]]
    assert left and all(o["reason"] in REASONS for o in left)
    assert all(o["reason"] is None for o in r["objects"] if o["in_correct_bin"])
    assert {o["reason"] for o in left} <= {"time limit", "covered", "held"}
    assert r["events_total"] == len(r["events"])


def _objects(pack, in_bin: dict[str, str | None], correct: set[str]) -> list[dict]:
    return [{"name": o.name, "class": o.object_class, "bin": in_bin.get(o.name), "in_correct_bin": o.name in correct}
            for o in pack.objects]


def test_object_reasons_name_the_cause():
    cell, pack = load_cell("ur10_x2"), load_pack("nissan_env200")
    names = [o.name for o in pack.objects]
    objs = _objects(pack, {"Battery_Top": "top_bin_1", "Screw_1": "cable_bin_1"}, {"Battery_Top"})
    removed = {n: n in ("Battery_Top", "Screw_1", "Screw_2") for n in names}
    reasons = object_reasons(cell, pack, objs, removed=removed, held={"Screw_3": "ur10_1"}, end="time limit")
    assert reasons["Battery_Top"] is None and reasons["Screw_1"] == "wrong bin"
    assert reasons["Screw_2"] == "dropped outside a bin" and reasons["Screw_3"] == "held"
    assert reasons["Cable_1"] == "time limit"  # its screws are out: only time stopped it
    assert reasons["Cable_2"] == "covered"  # Screw_3 (held) is out of the way, Screw_4 still holds it
    assert reasons["Battery_Module"] == "covered"
    stalled = object_reasons(cell, pack, objs, removed=removed, held={}, end="stall")
    assert stalled["Cable_1"] == "stall"
    # a robot out of the run: the objects only it reaches with a bin are "robot down"
    one = load_cell("ur10_x1")
    down = object_reasons(one, pack, _objects(pack, {}, set()), removed={n: False for n in names}, held={},
                          end="tree", downed={one.robots[0].name})
    assert down["Battery_Top"] == "robot down"
    # left in place, uncovered, and no track ever lay on it: perception never found it (unless time ran out first)
    unseen = {n: object_reasons(cell, pack, objs, removed=removed, held={}, end=end, never_seen={"Cable_1", "Cable_2"})
              for n, end in (("tree", "tree"), ("stall", "stall"), ("time", "time limit"))}
    assert unseen["tree"]["Cable_1"] == unseen["stall"]["Cable_1"] == "never seen"
    assert unseen["time"]["Cable_1"] == "time limit"
    assert unseen["tree"]["Cable_2"] == "covered"  # Screw_4 still holds it: that comes first


def test_end_message_for_a_complete_run_is_none():
    assert end_message({"complete": True}) is None


def test_the_report_is_written_before_the_recording_is_closed_and_survives_its_failure(tmp_path):
    rrd_dir = tmp_path / "rec"
    ep = Episode(RunOptions(perception="oracle", time_limit_s=0.5, rrd=rrd_dir / "x.rrd"))
    written: list[dict] = []
    ep.on_report = lambda r: written.append(json.loads(json.dumps(r)))
    (rrd_dir / "x.rrd" / "in_the_way").mkdir(parents=True)  # a folder where the recording must go: it cannot be moved into place
    try:
        report = ep.run()
    finally:
        ep.close()
    assert written and written[0]["sim_time_s"] == report["sim_time_s"]  # out before the recording was closed
    assert "recording_error" in report and written[-1]["recording_error"] == report["recording_error"]


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_a_signal_stops_the_run_at_the_next_tick_with_a_report_and_a_closed_recording(sig, tmp_path):
    rrd, report = tmp_path / "run.rrd", tmp_path / "run.json"
    proc = subprocess.Popen([sys.executable, "-m", "bt_disasm", "run", "--perception", "oracle", "--rrd", str(rrd),
                             "--report", str(report)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    part = rrd.with_name(rrd.name + ".part")
    deadline = time.time() + 120
    while not part.exists() and time.time() < deadline and proc.poll() is None:
        time.sleep(0.2)
    time.sleep(2.0)  # a couple of seconds into the run
    proc.send_signal(sig)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert "Traceback" not in err + out
    r = json.loads(report.read_text())
    assert r["status"] == "INTERRUPTED" and r["end"] == "interrupted" and r["complete"] is False
    assert rrd.exists() and not part.exists()
    (entry,) = RrdReader(rrd).recordings()
    assert entry.application_id == "bt_disasm"
    assert any(ch.num_rows for ch in RrdReader(rrd).stream())  # the file reads back to its end


def test_an_object_no_robot_can_pick_is_reported_given_up_not_left_silently():
    # a 5 cm cell 1 mm from a tray wall: over its centre, the only place the cup fits, the wrist meets the wall;
    # the robot gives it up after failing to reach it from home (give_up_tries), and the run ends with it in the tray
    pack = Path(__file__).parent / "data" / "user_packs" / "cell_against_wall.yaml"
    from bt_disasm.executor import run_episode

    r = run_episode(RunOptions(cell="ur10_x1", pack=str(pack), perception="oracle", seed=0, time_limit_s=120.0))
    reasons = {o["name"]: o["reason"] for o in r["objects"]}
    assert reasons == {"Top": None, "Free": None, "Stuck": "given up"}
    assert not r["complete"] and r["stall"] is None
    assert end_message(r).endswith("2/3 objects in their right bin; not: 1 given up")


def test_objects_perception_never_found_are_reported_never_seen():
    # cylindrical cells, a shape learned perception was never trained on: the tree ends with most of them in the
    # tray, unseen; the report says so instead of "tree ended"
    pack = Path(__file__).parent / "data" / "user_packs" / "cylinder_grid.yaml"
    from bt_disasm.executor import run_episode

    r = run_episode(RunOptions(cell="ur10_x2", pack=str(pack), perception="learned", seed=0, time_limit_s=120.0))
    unseen = [o for o in r["objects"] if o["reason"] == "never seen"]
    assert unseen and all(o["class"] == "leaf_cell" and o["t_start"] is None for o in unseen)
    assert r["end"] == "tree" and not r["complete"]
    assert f"{len(unseen)} never seen" in end_message(r)


def test_a_bus_bar_longer_than_its_bin_goes_in_along_the_diagonal_and_lies_on_the_floor():
    # 36 cm bars and 30 cm plate bins: square on they would lie on the bin's walls (pack check refused the pack);
    # along the diagonal they lie on its floor
    import math

    import pybullet

    from bt_disasm.executor import Episode

    pack = Path(__file__).parent / "data" / "user_packs" / "long_bars.yaml"
    ep = Episode(RunOptions(cell="ur10_x1", pack=str(pack), perception="oracle", seed=0, time_limit_s=120.0))
    try:
        r = ep.run()
        assert r["complete"] and r["collisions"] == 0
        bins = {b.name: b for b in ep.cell.bins}
        for name in ("Bus_1", "Bus_2"):
            (x, y, z), orn = ep.world.object_pose(name)
            b = bins[ep.object_in_bin(name)]
            assert b.object_class == "plate" and z < b.size[2] / 2  # on the floor (or the other bar), not on the walls
            yaw = math.degrees(pybullet.getEulerFromQuaternion(orn)[2])
            assert abs((yaw % 90.0) - 45.0) < 10.0  # along a diagonal
    finally:
        ep.close()
