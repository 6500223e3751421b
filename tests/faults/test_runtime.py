"""What is still work when a robot is down (no simulator): tracks only downed robots stand in the way of, and
what lies only under those, are nobody's work, so the others stop instead of waiting for ever."""

from types import SimpleNamespace

import numpy as np

from bt_disasm.config import load_cell, load_pack
from bt_disasm.coordination import CoordinationParams, Coordinator
from bt_disasm.faults.injector import FaultInjector
from bt_disasm.faults.runtime import FaultRuntime, covered_by, hidden_behind, live_work
from bt_disasm.faults.spec import FaultSpec
from bt_disasm.worldmodel import Track, WorldModel


def _track(i: int, cls: str, x: float, y: float, top: float, size: float) -> Track:
    return Track(i, cls, np.array([x, y, top]), (x, y, size, size, 0.0), top, 1.0, 0.0, 0.0)


def _services():
    cell = load_cell("ur10_x2")
    co = Coordinator(CoordinationParams(yield_after_s=1.0), tuple(r.name for r in cell.robots))
    inj = FaultInjector(FaultSpec.parse("robot_down=ur10_1@0"), 0)
    inj.down["ur10_1"] = 0.0
    co.robot_down("ur10_1", 0.0)
    co.update(0.0, {"ur10_1", "ur10_2"}, {"ur10_1", "ur10_2"}, 0)
    co.update(2.0, {"ur10_1", "ur10_2"}, {"ur10_1", "ur10_2"}, 0)
    model = WorldModel((-1, -1, 0), (1, 1, 1))
    return SimpleNamespace(cell=cell, faults=inj, coordinator=co), model


def test_what_lies_only_under_a_target_left_to_a_downed_robot_is_no_work():
    sv, model = _services()
    cover = _track(1, "battery_top", 0.0, 0.0, 0.13, 0.5)
    cell_under = _track(2, "leaf_cell", 0.1, 0.1, 0.04, 0.1)
    free = _track(3, "leaf_cell", 0.3, -0.1, 0.04, 0.1)  # beside the cover, not under it
    for t in (cover, cell_under, free):
        model.tracks[t.id] = t
    tracks = [cover, cell_under, free]
    assert [t.id for t in live_work(sv, model, tracks, 0.85)] == [1, 2, 3]
    sv.coordinator.hold_off("ur10_2", 1, 2.0, blocked=True, blockers=frozenset({"ur10_1"}))
    assert [t.id for t in live_work(sv, model, tracks, 0.85)] == [3]


def test_covered_by_follows_covers_and_holds_through_the_pack():
    pack = load_pack("nissan_env200")
    top = next(o.name for o in pack.objects if "*" in o.covers)
    assert set(covered_by(pack, [top])) == {o.name for o in pack.objects} - {top}
    screw = next(o for o in pack.objects if o.holds)
    assert set(screw.holds) <= set(covered_by(pack, [screw.name]))


def test_a_track_seen_in_part_past_a_left_cover_is_no_work_either():
    sv, model = _services()
    cover = _track(1, "battery_top", 0.0, 0.0, 0.13, 0.5)  # spans -0.25 .. 0.25
    peeking = _track(2, "leaf_cell", 0.29, 0.0, 0.04, 0.06)  # its visible part starts 1 cm past the cover's edge
    peeking.occluded = True
    far = _track(3, "leaf_cell", 0.45, 0.0, 0.04, 0.06)  # 17 cm out: more than the parallax of 9 cm of height
    far.occluded = True
    for t in (cover, peeking, far):
        model.tracks[t.id] = t
    assert hidden_behind(peeking, [cover, far], 0.66) == [cover] and hidden_behind(far, [cover, peeking], 0.66) == []
    sv.coordinator.hold_off("ur10_2", 1, 2.0, blocked=True, blockers=frozenset({"ur10_1"}))
    assert [t.id for t in live_work(sv, model, [cover, peeking, far], 0.85)] == [3]
    peeking.occluded = False  # seen whole beside the cover: something to take
    assert [t.id for t in live_work(sv, model, [cover, peeking, far], 0.85)] == [2, 3]


def test_covered_by_follows_stacks():
    pack = load_pack("generated:5")
    cells = [o for o in pack.objects if o.name.startswith("Leaf_Cell_1_")]
    top = max(cells, key=lambda o: o.xyz[2])
    assert set(covered_by(pack, [top.name])) == {o.name for o in cells} - {top.name}
    assert covered_by(pack, [min(cells, key=lambda o: o.xyz[2]).name]) == []  # the bottom cell rests on the floor


def test_a_downed_robot_over_a_bin_of_another_class_keeps_what_it_holds():
    cell = load_cell("ur10_x2")
    screw_bin = next(b for b in cell.bins if b.object_class == "screw")
    cable_bin = next(b for b in cell.bins if b.object_class == "cable")
    at = {}
    world = SimpleNamespace(
        object_pose=lambda name: (np.array([*at["xy"], 0.5]), np.array([0, 0, 0, 1.0])),
        objects={"Cable_1": SimpleNamespace(spec=SimpleNamespace(object_class="cable"))},
    )
    dropped = []
    sv = SimpleNamespace(cell=cell, world=world, grippers={"ur10_2": SimpleNamespace(held="Cable_1")},
                         pack=SimpleNamespace(over_tray=lambda x, y, inset=0.0: False))
    rt = FaultRuntime(sv, None, 1 / 30)
    rt._drop_held = lambda robot, now, onto_floor=False: dropped.append(robot) or "Cable_1"
    at["xy"] = screw_bin.center
    assert rt._let_go("ur10_2", 9.0) == f", still holding Cable_1 (over {screw_bin.name}, a bin for screw)"
    assert rt.kept_by_down == {"ur10_2": "Cable_1"} and dropped == []
    rt.kept_by_down.clear()
    at["xy"] = cable_bin.center  # its own class's bin: it falls in, sorted right
    assert rt._let_go("ur10_2", 9.0) == ", dropping Cable_1" and dropped == ["ur10_2"] and rt.kept_by_down == {}
