"""WorldModel: lifting an object away makes what lay under it stale (it was seen only in part, from the side)
until a camera sees it again (RankTargets skips stale tracks: a fresh look first)."""

import dataclasses
import math

import numpy as np
import pytest

from bt_disasm.perception.detection import Detection
from bt_disasm.worldmodel import TrackState, WorldModel


def _det(z: float, cx: float = 0.2, cy: float = 0.1) -> Detection:
    return Detection("leaf_cell", 0.9, "r", (0.0, 0.0), (0, 0, 1, 1), np.array([cx, cy, z]), (cx, cy, 0.16, 0.18, 0.0), z, 500, False)


def test_lifting_an_object_makes_the_one_under_it_stale_until_seen_again():
    m = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    top, under = m.update([_det(0.05), _det(0.04)], 1.0, tools=[])
    beside = m.update([_det(0.04, cx=-0.2)], 1.0, tools=[])[0]
    assert m.covered(under) and not under.stale
    m.set_state(top.id, TrackState.GRASPED, "ur10_1")
    assert under.stale and not m.covered(under)
    assert not beside.stale  # not under it
    m.update([_det(0.04)], 2.0, tools=[])  # a fresh look at it
    assert not under.stale and under.last_seen == 2.0


def test_set_for_a_detector_that_misses_a_new_track_waits_for_a_second_sighting_and_a_loss_needs_a_streak():
    m = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    assert not m.update([_det(0.04)], 1.0, tools=[])[0].stale  # default: picked on first sight
    m = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    m.confirm_new, m.misses_to_lose = True, 3
    (tr,) = m.update([_det(0.04)], 1.0, tools=[])
    assert tr.stale
    m.update([_det(0.04)], 2.0, tools=[])
    assert not tr.stale and tr.observations == 2
    for k in range(3):
        m.update([], 3.0 + k, tools=[], view_check=lambda t: True)
        assert (tr.state == TrackState.LOST) == (k == 2)


def test_a_new_track_near_where_a_dropped_object_fell_finds_it_again():
    m = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    m.missing[7] = ("leaf_cell", np.array([0.2, 0.1]))
    m.update([_det(0.02, cx=-0.2)], 1.0, tools=[])  # another leaf cell, far off
    assert 7 in m.missing
    m.update([_det(0.02, cx=0.25)], 2.0, tools=[])
    assert m.missing == {}


def _turned_tray_gate():
    """A 0.50 x 0.40 m tray with 10 mm walls, its rim at 0.12 m, centred at (0.05, 0) and turned 10 degrees."""
    from bt_disasm.worldmodel import TrayGate

    return TrayGate((0.05, 0.0), math.radians(10.0), (0.24, 0.19), 0.12)


def _in_pack_frame(gate, px: float, py: float) -> tuple[float, float]:
    c, s = math.cos(gate.yaw), math.sin(gate.yaw)
    return gate.origin_xy[0] + c * px - s * py, gate.origin_xy[1] + s * px + c * py


def test_the_tray_gate_refuses_what_lies_over_a_wall_below_the_rim_and_passes_what_stands_on_it():
    g = _turned_tray_gate()
    wall_x = _in_pack_frame(g, 0.245, 0.0)  # the middle of the +x wall (the inside ends at 0.24)
    wall_y = _in_pack_frame(g, 0.0, -0.196)  # 6 mm beyond the inside, into the -y wall
    inside = _in_pack_frame(g, 0.236, -0.186)  # a screw in the corner: its centre 4 mm inside both walls
    edge = _in_pack_frame(g, 0.244, 0.0)  # 4 mm beyond the inside: within the perception margin
    beyond = _in_pack_frame(g, 0.30, 0.10)  # outside the tray
    assert not g.admits(*wall_x, 0.072) and not g.admits(*wall_y, 0.064)  # a side face of the wall seen as a plate
    assert not g.admits(*wall_x, 0.121)  # its rim
    assert not g.admits(*beyond, 0.03)
    assert g.admits(*inside, 0.02) and g.admits(*edge, 0.05)
    assert g.admits(*wall_x, 0.13) and g.admits(*beyond, 0.13)  # the cover on the walls, a cable knocked onto one
    # the yaw is used: a corner of the turned tray's inside lies beyond the inside of the same tray unturned
    corner = _in_pack_frame(g, 0.235, 0.185)
    assert g.admits(*corner, 0.02)
    assert not dataclasses.replace(g, yaw=0.0).admits(*corner, 0.02)


def _plate(cx: float, cy: float, top: float) -> Detection:
    return Detection("plate", 0.9, "r", (0.0, 0.0), (0, 0, 1, 1), np.array([cx, cy, top]), (cx, cy, 0.01, 0.033, 0.3), top, 80, True)


def test_a_world_model_with_a_tray_gate_makes_no_track_of_a_wall_and_keeps_what_is_inside():
    g = _turned_tray_gate()
    m = WorldModel((-0.4, -0.3, 0.0), (0.5, 0.3, 0.2), tray=g)
    m.confirm_new, m.misses_to_lose = True, 3  # set for a detector that misses (the detect fault)
    for t in (1.0, 2.0, 3.0):
        assert m.update([_plate(*_in_pack_frame(g, 0.245, -0.1), 0.072)], t, tools=[]) == []
    assert m.tracks == {} and m.refused == 3
    (tr,) = m.update([_plate(*_in_pack_frame(g, 0.22, -0.1), 0.02)], 4.0, tools=[])
    assert tr.object_class == "plate" and m.refused == 3
    # without a gate (a world model built without a pack) the same ghost is a track, as before
    free = WorldModel((-0.4, -0.3, 0.0), (0.5, 0.3, 0.2))
    assert len(free.update([_plate(*_in_pack_frame(g, 0.245, -0.1), 0.072)], 1.0, tools=[])) == 1


def test_services_give_the_world_model_the_gate_of_the_pack_tray():
    from bt_disasm.config import load_pack
    from bt_disasm.services import Services
    from bt_disasm.worldmodel import TrayGate

    pack = load_pack("generated:11")  # a turned tray
    m = WorldModel((-0.4, -0.3, 0.0), (0.5, 0.3, 0.2))
    Services(world=None, cell=None, pack=pack, model=m, motion=None, reservations=None, cameras={}, grippers={}, perception=None, coordinator=None)
    assert m.tray == TrayGate.from_pack(pack)
    assert m.tray.yaw == pack.yaw and m.tray.rim_z == pack.tray_top_z
    assert m.tray.half_inside == (pack.tray.outer[0] / 2 - pack.tray.wall, pack.tray.outer[1] / 2 - pack.tray.wall)
    for o in pack.objects:  # every object of the pack, where the pack file puts it, is admitted
        x, y, z = pack.world_xyz(o)
        assert m.tray.admits(x, y, z + o.half_height), o.name


def _piece(cls: str, z: float, cx: float, cy: float, sx: float, sy: float, partial: bool = False) -> Detection:
    return Detection(cls, 0.9, "r", (0.0, 0.0), (0, 0, 1, 1), np.array([cx, cy, z]), (cx, cy, sx, sy, 0.0), z, 200, partial)


def test_a_track_seen_first_only_in_part_from_a_passing_view_is_provisional_until_seen_again():
    # generated:115: the strip of a leaf cell at the border of a look from the bin, read as a plate, was picked at once
    m = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    (cell,) = m.update([_piece("leaf_cell", 0.03, 0.1, -0.11, 0.16, 0.18)], 1.0, tools=[])
    (strip,) = m.update([_piece("plate", 0.04, 0.1, -0.11, 0.022, 0.089, partial=True)], 1.0, tools=[], passing=True)
    assert strip.provisional and strip not in m.unfinished()  # no work: a phantom would keep the robots waiting
    assert not m.covered(cell)  # covering nothing (the cup's guarded descent stops on what is really there)
    # seen in part from a passing pose again (generated:214: a robot waiting there looked three times): the same guess
    m.update([_piece("plate", 0.04, 0.1, -0.11, 0.022, 0.089, partial=True)], 2.0, tools=[], passing=True)
    assert strip.provisional and strip not in m.unfinished()
    m.update([_piece("plate", 0.04, 0.1, -0.11, 0.022, 0.089, partial=True)], 3.0, tools=[])  # from home
    assert not strip.provisional and strip in m.unfinished() and m.covered(cell)  # seen again: it is there
    (strip2,) = m.update([_piece("plate", 0.04, -0.2, 0.1, 0.022, 0.089, partial=True)], 4.0, tools=[], passing=True)
    m.update([_piece("plate", 0.04, -0.2, 0.1, 0.022, 0.089)], 5.0, tools=[], passing=True)
    assert strip2.provisional is False  # seen whole from a passing pose
    (whole,) = m.update([_piece("leaf_cell", 0.03, -0.2, 0.1, 0.16, 0.18)], 1.0, tools=[], passing=True)
    assert not whole.provisional
    (cover,) = m.update([_piece("battery_top", 0.12, 0.0, 0.25, 0.3, 0.2, partial=True)], 1.0, tools=[])
    assert not cover.provisional  # cut by the border of a home view, which the next look repeats: taken as it is


def test_a_smaller_track_of_another_class_level_with_an_object_seen_whole_is_a_piece_of_it():
    # generated:134: the corner of a bottom leaf cell, read as a plate; the whole cell seen later, level with it
    m = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    (corner,) = m.update([_piece("plate", 0.0197, 0.25, 0.043, 0.018, 0.03)], 1.0, tools=[])
    (plate_on_cell,) = m.update([_piece("plate", 0.0197 + 0.0055, 0.15, -0.02, 0.09, 0.044)], 1.0, tools=[])
    (cell,) = m.update([_piece("leaf_cell", 0.0197, 0.183, -0.024, 0.178, 0.167)], 2.0, tools=[])
    assert corner.state == TrackState.LOST  # one top face, one object
    assert plate_on_cell.state == TrackState.DETECTED  # 5.5 mm higher: it lies on the cell
    assert m.covered(cell)
    # seen only in part, the cell proves nothing about what lies level beside it
    m2 = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    (corner2,) = m2.update([_piece("plate", 0.0197, 0.25, 0.043, 0.018, 0.03)], 1.0, tools=[])
    m2.update([_piece("leaf_cell", 0.0197, 0.183, -0.024, 0.178, 0.167, partial=True)], 2.0, tools=[])
    assert corner2.state == TrackState.DETECTED


def test_a_lifted_object_leaves_a_shadow_until_a_camera_sees_the_place():
    # a tall stack's top cell lifted: the camera saw only its top, so the next cell is unknown; motion planning
    # keeps out of the place (planning.scene mirrors the shadow) until a look sees it
    m = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    (top,) = m.update([_piece("leaf_cell", 0.08, -0.18, 0.08, 0.1, 0.13)], 1.0, tools=[])
    m.set_state(top.id, TrackState.CLAIMED, "r1")
    assert not m.shadows
    m.set_state(top.id, TrackState.GRASPED, "r1")
    (sh,) = m.shadows.values()
    assert sh.footprint == top.footprint and 0.07 < sh.top_z < 0.08
    m.update([], 2.0, tools=[], sees=lambda point: False)  # hidden (the carried cell over it) or out of view
    assert m.shadows
    seen = []
    m.update([], 3.0, tools=[], sees=lambda point: seen.append(point) or True)
    assert not m.shadows and np.allclose(seen[0], [-0.18, 0.08, sh.top_z])
    # a look that finds what lay under it ends the shadow too, whatever it sees at the footprint's centre
    m.set_state(top.id, TrackState.GRASPED, "r1")
    m.update([_piece("leaf_cell", 0.09, -0.18, 0.08, 0.1, 0.13)], 4.0, tools=[], sees=lambda point: False)  # higher: not under it
    assert m.shadows
    m.update([_piece("leaf_cell", 0.07, -0.17, 0.09, 0.1, 0.13)], 5.0, tools=[], sees=lambda point: False)
    assert not m.shadows


def test_what_awaits_a_look_is_every_shadow_and_every_track_to_be_seen_again():
    # SeesAwaited lets a blocked robot wait where it stands only if its view covers these places
    m = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    top, under = m.update([_det(0.05), _det(0.04)], 1.0, tools=[])
    (beside,) = m.update([_det(0.04, cx=-0.2)], 1.0, tools=[])
    assert m.awaiting_look() == []  # all seen whole: nothing to look at again
    m.set_state(top.id, TrackState.GRASPED, "ur10_1")
    awaited = m.awaiting_look()
    # the lifted cell's place (its shadow, just under its top) and the cell under it, now stale
    assert len(awaited) == 2
    assert any(np.allclose(p[:2], top.grasp_point[:2]) and p[2] < top.top_z for p in awaited)
    assert any(np.allclose(p, under.grasp_point) for p in awaited)
    assert not any(np.allclose(p, beside.grasp_point) for p in awaited)
    m.update([_det(0.04)], 2.0, tools=[], sees=lambda point: True)  # a fresh look sees the place and the cell
    assert m.awaiting_look() == []


def test_where_a_cup_felt_nothing_the_same_detection_is_refused_but_not_one_beside_or_below_it():
    # generated:139: learned perception kept seeing a patch where nothing was; every look made a fresh track and
    # the robots came down on it every 3 s until the watchdog
    m = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    (phantom,) = m.update([_det(0.04)], 1.0, tools=[])
    m.felt_nothing(phantom.id, 0.011)
    assert phantom.state == TrackState.LOST
    assert m.update([_det(0.0405, cx=0.205)], 2.0, tools=[]) == [] and m.refused == 1  # the same thing again
    (below,) = m.update([_det(0.03)], 3.0, tools=[])  # a cell's top 1 cm lower: what the track misjudged
    (beside,) = m.update([_det(0.04, cx=0.23)], 3.0, tools=[])  # 3 cm off: the cup's face did not cover it
    assert below.state == beside.state == TrackState.DETECTED


def _strip(camera: str, cy: float, partial: bool = True) -> Detection:
    """A strip of a 0.63 x 0.46 m cover at 0.13 m, as one camera sees it from home, cut at its image's border."""
    return Detection("battery_top", 0.9, camera, (0.0, 0.0), (0, 0, 1, 1), np.array([0.0, cy, 0.13]), (0.0, cy, 0.63, 0.166, 0.0),
                     0.13, 900, partial)


def test_two_views_of_one_object_cut_at_their_borders_are_linked_and_never_claimed_by_two_robots():
    # two robots side by side off the pack's axis: each saw a strip of the cover, 13 cm apart; each claimed one and
    # both lifted the cover (protective stops, the cover dropped outside its bin)
    from bt_disasm.reservations import Reservations

    m = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    book = Reservations(m, {})
    (north,) = m.update([_strip("ur10_1", 0.147)], 0.0, tools=[], seen_empty=lambda p: False)
    (south,) = m.update([_strip("ur10_2", -0.148)], 0.0, tools=[], seen_empty=lambda p: False)
    assert north.id != south.id and north.maybe_same == {south.id} and south.maybe_same == {north.id}
    assert book.claim(north.id, "ur10_1", 0.0)
    assert not book.claim(south.id, "ur10_2", 0.0)  # perhaps the object ur10_1 has claimed
    m.set_state(north.id, TrackState.GRASPED, "ur10_1")
    assert south.stale  # perhaps lifted with it: a look first


def test_views_cut_at_their_borders_stay_apart_when_the_look_sees_empty_space_between_them():
    m = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    (a,) = m.update([_strip("ur10_1", 0.147)], 0.0, tools=[])
    gap = m.update([_strip("ur10_2", -0.148)], 0.0, tools=[], seen_empty=lambda p: abs(p[1]) < 0.05)[0]
    assert a.maybe_same == set() and gap.maybe_same == set()  # the floor seen between them: two objects
    whole = m.update([_strip("ur10_2", -0.148, partial=False)], 0.0, tools=[])[0]
    assert whole is gap  # seen again (associated), and a whole view links nothing
    (c,) = m.update([dataclasses.replace(_strip("ur10_2", 0.2), object_class="plate")], 0.0, tools=[])
    (d,) = m.update([dataclasses.replace(_strip("ur10_1", -0.2), object_class="plate", top_z=0.14,
                                         grasp_point=np.array([0.0, -0.2, 0.14]))], 0.0, tools=[])
    assert c.maybe_same == set() and d.maybe_same == set()  # 10 mm apart in height: two top faces


def test_views_cut_at_their_borders_grow_a_track_to_hold_them_all_even_once_claimed():
    # five robots round the pack each saw part of the cover; the first view (50 cm of its 66) was claimed at once,
    # the planner carried a cover 16 cm short, and an arm came down on the real one
    from bt_disasm.worldmodel import footprint_union

    def part(cx: float, sx: float, partial: bool = True) -> Detection:
        return Detection("battery_top", 0.9, "r", (0.0, 0.0), (0, 0, 1, 1), np.array([cx, 0.0, 0.13]), (cx, 0.0, sx, 0.40, 0.0),
                         0.13, 900, partial)

    m = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    (tr,) = m.update([part(-0.08, 0.50)], 0.0, tools=[])
    m.set_state(tr.id, TrackState.CLAIMED, "ur10_1")
    m.update([part(0.0, 0.66)], 0.0, tools=[])  # another robot's view, cut too, but wider
    assert np.allclose(tr.footprint[:4], (-0.0, 0.0, 0.66, 0.40), atol=1e-9)  # -0.33 .. 0.33: both views
    assert np.allclose(tr.grasp_point, [-0.08, 0.0, 0.13])  # claimed: where its robot is going
    m.update([part(0.02, 0.64, partial=False)], 0.0, tools=[])  # seen whole at last: that is its size
    assert np.allclose(tr.footprint[:4], (0.02, 0.0, 0.64, 0.40)) and not tr.partial
    m.update([part(0.1, 0.5)], 0.0, tools=[])  # a view cut again tells less than the whole one
    assert np.allclose(tr.footprint[:4], (0.02, 0.0, 0.64, 0.40))
    # turned footprints: the union is turned as the first
    u = footprint_union((0.0, 0.15, 0.63, 0.166, 0.0), (0.0, -0.15, 0.166, 0.63, -math.pi / 2))
    assert np.allclose(u, (0.0, 0.0, 0.63, 0.466, 0.0), atol=1e-6)


def test_a_view_cut_at_its_border_grows_a_track_by_what_it_saw_not_by_its_turned_rectangle():
    # three robots round a raised tray (ur10_x3, two cameras turned 120 degrees): each saw part of the 0.58 x 0.50 m
    # cover, and the rectangles fitted round those parts were turned along the image borders (-30 and -60
    # degrees); grown by them the cover became 0.73 x 0.84 m, over a robot's shoulder, and nobody could move
    from bt_disasm.worldmodel import footprint_corners

    cover = (-0.049, 0.001, 0.578, 0.501, 0.0)
    inside = footprint_corners((-0.049, 0.001, 0.56, 0.48, 0.0))  # what the second view saw: all of it on the cover
    seen = inside[inside[:, 0] > -0.1]  # cut at its image's border
    turned = (0.029, 0.059, 0.508, 0.544, -0.524)  # the rectangle fitted round that part, turned 30 degrees

    def view(footprint, hull) -> Detection:
        return Detection("battery_top", 0.9, "r", (0.0, 0.0), (0, 0, 1, 1), np.array([*footprint[:2], 0.21]), footprint,
                         0.21, 900, True, top_hull_xy=hull)

    seen = np.vstack([seen, [[-0.1, 0.24], [-0.1, -0.24]]])
    m = WorldModel((-0.5, -0.5, 0.0), (0.5, 0.5, 0.4))
    (tr,) = m.update([view(cover, None)], 0.0, tools=[])
    m.update([view(turned, seen)], 0.0, tools=[])
    assert np.allclose(tr.footprint, cover, atol=1e-9)  # nothing seen outside the cover: it does not grow
    m2 = WorldModel((-0.5, -0.5, 0.0), (0.5, 0.5, 0.4))
    (tr2,) = m2.update([view(cover, None)], 0.0, tools=[])
    m2.update([view(turned, None)], 0.0, tools=[])  # without the outline, the turned rectangle's corners count
    assert tr2.footprint[2] > 0.7 and tr2.footprint[3] > 0.7


def test_a_pick_allows_for_every_active_piece_a_track_may_be_one_object_with():
    # generated:102, four robots: ur10_1 picked the one of two cover pieces that was 8 cm short of ur10_2's side, and
    # the real cover came 2.9 cm from ur10_2's arm once on the cup
    m = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    (north,) = m.update([_strip("ur10_1", 0.147)], 0.0, tools=[], seen_empty=lambda p: False)
    (south,) = m.update([_strip("ur10_2", -0.148)], 0.0, tools=[], seen_empty=lambda p: False)
    cx, cy, sx, sy, _ = m.extent(north)
    assert (cx, sx) == (north.footprint[0], north.footprint[2])  # the strips lie side by side along y
    assert cy == pytest.approx((0.147 + (-0.148)) / 2, abs=1e-6)
    assert sy == pytest.approx(0.147 - (-0.148) + north.footprint[3], abs=1e-6)  # both strips, and the gap
    assert m.extent(south)[3] == pytest.approx(sy, abs=1e-6)
    m.set_state(south.id, TrackState.LOST)
    assert m.extent(north) == north.footprint  # a piece no longer there is nothing to allow for
    lone = m.update([_det(0.05)], 1.0, tools=[])[0]
    assert m.extent(lone) == lone.footprint
