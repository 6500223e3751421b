"""The shared world model: object tracks fused from every robot's camera, with their lifecycle.

Why one model for all robots: it is the only truth the robots share (the paper passes it as a ROS message;
here it sits on the blackboard at ``/objects``). Perception adds and updates tracks; only the gripper and
Drop move a track to grasped/removed, so an object hidden under an arm is not taken for gone.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import Enum

import numpy as np

from .perception.detection import Detection


class TrackState(str, Enum):
    DETECTED = "detected"
    CLAIMED = "claimed"
    GRASPED = "grasped"
    REMOVED = "removed"
    LOST = "lost"  # seen to be gone without a grasp (a false detection, or knocked away)


ACTIVE = (TrackState.DETECTED, TrackState.CLAIMED)

# a detection's footprint centre may lie this far beyond the tray's inside before it is refused: about twice the
# learned model's worst p95 grasp-point error on generated packs (1.5-2.5 mm; docs/perception.md). A real object
# in the tray has its centre at least half its narrowest width (4.5 mm for a screw) inside the walls as well
TRAY_MARGIN_M = 0.005
# ... unless its top is this far above the rim: the thinnest object (a 5 mm plate) lying on a wall stands higher
RIM_CLEAR_M = 0.002


@dataclass(frozen=True)
class TrayGate:
    """Where a detection can be something to take: over the tray's inside, or standing on its rim.

    Why: a look that sees part of a wall (its inner face, its rim) may take it for an object. Such a ghost sits
    where nothing can lie, with its centre over the wall or beyond it and its top at or below the rim; no look
    ever finds a surface below it, so it is never dropped, and work seems to remain after the last object is out
    (three watchdog ends with detect faults, generated packs 10 and 11). An object really on the walls (the cover,
    which spans them, or one knocked onto a wall) stands above the rim and passes.
    """

    origin_xy: tuple[float, float]
    yaw: float
    half_inside: tuple[float, float]  # half the inner extents, pack frame (outer less the walls)
    rim_z: float
    margin_m: float = TRAY_MARGIN_M
    rim_clear_m: float = RIM_CLEAR_M

    @classmethod
    def from_pack(cls, pack) -> TrayGate:
        """The gate of a :class:`bt_disasm.config.PackConfig`'s tray."""
        sx, sy, _ = pack.tray.outer
        w = pack.tray.wall
        return cls((pack.origin[0], pack.origin[1]), pack.yaw, (sx / 2 - w, sy / 2 - w), pack.tray_top_z)

    def admits(self, cx: float, cy: float, top_z: float) -> bool:
        """A footprint centred at world (cx, cy) with its top at ``top_z`` can be an object."""
        if top_z > self.rim_z + self.rim_clear_m:
            return True  # on the rim or above it (the cover)
        px, py = local_xy(self.origin_xy[0], self.origin_xy[1], self.yaw, cx, cy)
        return abs(px) <= self.half_inside[0] + self.margin_m and abs(py) <= self.half_inside[1] + self.margin_m


def local_xy(cx: float, cy: float, yaw: float, x: float, y: float) -> tuple[float, float]:
    """World (x, y) in the frame of a rectangle centred at (cx, cy) and turned by ``yaw``."""
    c, s = math.cos(yaw), math.sin(yaw)
    dx, dy = x - cx, y - cy
    return c * dx + s * dy, -s * dx + c * dy


def inside_footprint(footprint: tuple, x: float, y: float) -> bool:
    """Does world (x, y) lie in a footprint (cx, cy, sx, sy, yaw)?"""
    cx, cy, sx, sy, yaw = footprint
    px, py = local_xy(cx, cy, yaw, x, y)
    return abs(px) <= sx / 2 and abs(py) <= sy / 2


@dataclass
class Track:
    id: int
    object_class: str
    grasp_point: np.ndarray
    footprint: tuple[float, float, float, float, float]  # cx, cy, sx, sy, yaw
    top_z: float
    confidence: float
    first_seen: float
    last_seen: float
    observations: int = 1
    partial: bool = False
    occluded: bool = False  # its best view so far was partly hidden by something above it
    stale: bool = False  # what lay on it has been lifted away since it was last seen: look again first
    # seen once, only in part, from a passing pose: perhaps the edge of something bigger, its class guessed from the
    # edge. Not picked, covering nothing and no work until a second sighting confirms it (a phantom never is)
    provisional: bool = False
    state: TrackState = TrackState.DETECTED
    owner: str | None = None
    misses: int = 0
    cameras: set[str] = field(default_factory=set)
    # filled by the gripper when it takes the object, or seals on it and it will not come up (the simulator's
    # name, for the report only)
    object_name: str | None = None
    grasp_tool_yaw: float | None = None  # tool yaw when it was picked: how the object hangs from the cup
    # how tall it is, as far as the model knows when it is lifted: its top above what it lay on (the highest
    # track under it, else the tray's floor). Where it goes on a pile in a bin (planning.pick.drop_spot)
    height_m: float | None = None
    # tracks that may be this same object seen in part by other views (WorldModel._link_pieces): never claimed
    # by two robots at once
    maybe_same: set[int] = field(default_factory=set)
    # its class comes from what it weighed on the cup, not from a look (perception.payload): its footprint is
    # then the class's largest, round the grasp point, and where the object lies under the cup is not known
    weighed: bool = False

    @property
    def long_axis_yaw(self) -> float:
        cx, cy, sx, sy, yaw = self.footprint
        return yaw if sx >= sy else yaw + math.pi / 2

    @property
    def label(self) -> str:
        return f"{self.object_class}#{self.id}"

    def corners(self) -> np.ndarray:
        return footprint_corners(self.footprint)


def footprint_corners(footprint: tuple) -> np.ndarray:
    """The four corners (world x, y) of a footprint (cx, cy, sx, sy, yaw)."""
    cx, cy, sx, sy, yaw = footprint
    c, s = math.cos(yaw), math.sin(yaw)
    R = np.array([[c, -s], [s, c]])
    half = np.array([[sx, sy], [-sx, sy], [-sx, -sy], [sx, -sy]]) / 2
    return half @ R.T + np.array([cx, cy])


# two top faces this close in height are one surface: well under the thinnest object (a 5 mm plate lies 5.5 mm
# above the leaf cell it covers), well over the detector's error on a top face's height (under a millimetre)
LEVEL_M = 0.002


# what lay under a lifted object is believed to reach this far below the object's top face (the thinnest object,
# a 5 mm plate, less a millimetre of the detector's error), until a camera sees the place again
SHADOW_BELOW_TOP_M = 0.004


@dataclass(frozen=True)
class Shadow:
    """Where a lifted object lay. The camera saw only its top, so what is under it is unknown (a stack's next
    cell, a cable under a plate) until a camera sees the place again: motion planning keeps out of it as out of
    the object itself. Why: a robot that went straight on to a neighbouring stack passed through the space of a
    tall stack whose top cell another robot had just lifted, and its wrist grazed the next cell (1.5 mm)."""

    footprint: tuple[float, float, float, float, float]  # cx, cy, sx, sy, yaw of the lifted object
    top_z: float  # what lies below reaches at most this high

    @property
    def point(self) -> np.ndarray:
        return np.array([self.footprint[0], self.footprint[1], self.top_z])

    def holds(self, d: Detection) -> bool:
        """Is ``d`` something under the lifted object (its centre inside the footprint, its top no higher)?"""
        return inside_footprint(self.footprint, d.grasp_point[0], d.grasp_point[1]) and d.top_z <= self.top_z + LEVEL_M


# a detection this close in height to a track of its class may be the same top face seen again (the detector's
# error on a partly seen face's height stays well under it)
ASSOCIATE_LEVEL_M = 0.006
GAP_SAMPLES = 16  # points along the line between two pieces' centres that a look tests for empty space


def _gap_seen(a: Track, b: Track, seen_empty) -> bool:
    """Does the look see empty space (a surface well below the pieces' level) between two pieces' footprints?"""
    z = (a.top_z + b.top_z) / 2
    for f in np.linspace(0.0, 1.0, GAP_SAMPLES + 2)[1:-1]:
        x, y = (1 - f) * a.footprint[0] + f * b.footprint[0], (1 - f) * a.footprint[1] + f * b.footprint[1]
        if not (inside_footprint(a.footprint, x, y) or inside_footprint(b.footprint, x, y)) and seen_empty(np.array([x, y, z])):
            return True
    return False


def footprint_union(a: tuple, b: tuple, b_points: np.ndarray | None = None) -> tuple:
    """The smallest footprint turned as ``a`` (cx, cy, sx, sy, yaw) that holds both ``a`` and ``b`` (or, given,
    ``b_points``: the outline b's view really saw, world x, y). Why the outline: a view cut at the image's border
    sees part of a rectangle, and the rectangle fitted round that part is turned along the border and reaches past
    the object; three robots round a raised tray grew the cover 0.58 x 0.50 m that way to 0.73 x 0.84 m, over a
    robot's shoulder, and no robot could move."""
    cx, cy, sx, sy, yaw = a
    outline = footprint_corners(b).tolist() if b_points is None else np.asarray(b_points, dtype=float).reshape(-1, 2).tolist()
    pts = [local_xy(cx, cy, yaw, x, y) for x, y in outline] + [(sx / 2, sy / 2), (-sx / 2, -sy / 2)]
    (x0, x1), (y0, y1) = ((min(v), max(v)) for v in zip(*pts))
    c, s = math.cos(yaw), math.sin(yaw)
    mx, my = (x0 + x1) / 2, (y0 + y1) / 2
    return (cx + c * mx - s * my, cy + s * mx + c * my, x1 - x0, y1 - y0, yaw)


def _view_quality(v) -> int:
    """2: whole view, 1: partial (image border, beside a robot), 0: hidden in part by something above it."""
    return 0 if v.occluded else (1 if v.partial else 2)


def footprint_overlap(a: Track, b: Track) -> float:
    """Area of the intersection of two footprints over the smaller one's area (0..1), via polygon clipping."""
    import cv2

    pa = a.corners().astype(np.float32)
    pb = b.corners().astype(np.float32)
    area, _ = cv2.intersectConvexConvex(pa * 1000, pb * 1000)
    smaller = min(a.footprint[2] * a.footprint[3], b.footprint[2] * b.footprint[3]) * 1e6
    return float(area / smaller) if smaller > 0 else 0.0


class WorldModel:
    """Object tracks; association by class and footprint overlap, never by simulator identity."""

    def __init__(self, workspace_min, workspace_max, tray: TrayGate | None = None, floor_z: float | None = None):
        self.tracks: dict[int, Track] = {}
        self._next = 1
        self.ws_min = np.asarray(workspace_min, dtype=float)
        self.ws_max = np.asarray(workspace_max, dtype=float)
        self.version = 0  # bumps on every change, so behaviours can tell when to look again
        # track id -> (class, x-y where it fell): objects that fell off a gripper (an injected fault) and no
        # look has found again; work remains while any is missing
        self.missing: dict[int, tuple[str, np.ndarray]] = {}
        # looks in a row that should have seen a track and did not, before it is taken for gone; a detector known
        # to miss objects (an injected detect fault) needs a longer streak (bt_disasm.faults.runtime)
        self.misses_to_lose = 2
        # a new track waits for a second sighting before anyone picks it (it is made stale): with a detector that
        # misses objects, the first look may have missed what lies on it (set by bt_disasm.faults.runtime)
        self.confirm_new = False
        # where a detection can be an object (None: anywhere in the workspace box); Services sets it from the pack
        self.tray = tray
        self.refused = 0  # detections refused: by the tray gate, or where a cup felt nothing (what a debugging session asks first)
        # where a cup came down on a track's top face and felt nothing: (point on that face, radius of what the cup
        # covered for certain). A new detection there, level with it, is the same mistake
        self.felt_empty: list[tuple[np.ndarray, float]] = []
        self.shadows: dict[int, Shadow] = {}  # lifted track id -> where it lay, until a camera sees the place
        self.floor_z = float(self.ws_min[2]) if floor_z is None else floor_z  # what lies lowest lies on this

    # ---------------------------------------------------------------- queries
    def active(self) -> list[Track]:
        return [t for t in self.tracks.values() if t.state in ACTIVE]

    def grasped_by(self, robot: str) -> Track | None:
        """The track of what ``robot``'s cup holds (grasped, not yet dropped), if any."""
        return next((t for t in self.tracks.values() if t.state == TrackState.GRASPED and t.owner == robot), None)

    def unfinished(self) -> list[Track]:
        """Tracks not yet removed (including those held by a gripper), but the provisional."""
        return [t for t in self.tracks.values() if t.state in (*ACTIVE, TrackState.GRASPED) and not t.provisional]

    def awaiting_look(self) -> list[np.ndarray]:
        """The places only a fresh look can turn into work: where a lifted object lay (its shadow: what is
        under it?), and tracks nobody may pick before a camera sees them again (stale: what lay on them was
        lifted; provisional: seen once in part from a passing pose; occluded: seen half hidden)."""
        pts = [sh.point for sh in self.shadows.values()]
        pts += [t.grasp_point for t in self.tracks.values()
                if t.state == TrackState.DETECTED and (t.stale or t.provisional or t.occluded)]
        return pts

    def covered(self, track: Track) -> bool:
        """Another active track lies on top of this one (screws on cables, cables on the module)."""
        return bool(self.covering(track))

    def covering(self, track: Track) -> list[Track]:
        """The active tracks that lie on top of this one."""
        return [o for o in self.active() if o.id != track.id and not o.provisional and o.top_z > track.top_z + 0.002
                and footprint_overlap(o, track) > 0.02]

    # ---------------------------------------------------------------- updates
    def update(self, detections: list[Detection], t: float, tools: list[np.ndarray], view_check=None, passing: bool = False,
               sees=None, seen_empty=None) -> list[Track]:
        """Fuse one camera's detections. ``tools``: tool-tip positions of all robots (proprioception) so
        objects being carried are not mistaken for new ones. ``view_check(track) -> bool`` says whether the
        camera should have seen a track (in view, not occluded); unseen ones accumulate misses. ``passing``:
        the look is from a passing pose (not the robot's home, whose view is planned to take in the tray).
        ``sees(point) -> bool``: the camera sees that point, or what lies below it, unhidden (ends shadows).
        ``seen_empty(point) -> bool``: the camera looks through that point at a surface well beyond it (tells two
        objects seen in part from one seen in part twice)."""
        # a shadow ends when the camera sees the place, or sees something under it (a look that found the next
        # cell of a stack saw what the shadow stood for, even with an arm over the footprint's centre)
        for k in [k for k, sh in self.shadows.items() if (sees is not None and sees(sh.point)) or any(sh.holds(d) for d in detections)]:
            del self.shadows[k]
        touched: list[Track] = []
        seen_ids: set[int] = set()
        for d in detections:
            g = d.grasp_point
            if np.any(g < self.ws_min) or np.any(g > self.ws_max):
                continue  # in a bin, in the air, outside the pack
            if self.tray is not None and not self.tray.admits(d.footprint[0], d.footprint[1], d.top_z):
                self.refused += 1
                continue  # over a wall or beyond it, below the rim: part of the tray seen as an object
            if any(np.linalg.norm(g - tp) < 0.12 for tp in tools):
                continue  # at a gripper: being picked or carried
            tr = self._associate(d)
            if tr is None and not self.missing and self._felt_empty(d):
                self.refused += 1
                continue  # a cup came down there and felt nothing (unless an object fell off a gripper since)
            if tr is None:
                tr = Track(
                    id=self._next,
                    object_class=d.object_class,
                    grasp_point=d.grasp_point.copy(),
                    footprint=d.footprint,
                    top_z=d.top_z,
                    confidence=d.score,
                    first_seen=t,
                    last_seen=t,
                    partial=d.partial,
                    occluded=d.occluded,
                    cameras={d.camera},
                    stale=self.confirm_new,
                    # seen first only in part from a passing view (cut by its border, beside an arm): what shows
                    # may be the edge of something bigger (generated:115: a leaf cell's edge at the border of a
                    # look from the bin, taken for a plate and picked at once). A home view is the same every
                    # time: a second one adds nothing
                    provisional=passing and d.partial,
                )
                self.tracks[tr.id] = tr
                self._next += 1
                if d.partial:
                    self._link_pieces(tr, seen_empty)
                if self.missing:
                    self._found_again(tr)
            else:
                quality, mine = _view_quality(d), _view_quality(tr)
                if tr.state == TrackState.DETECTED and quality >= mine:
                    # better views replace worse ones (unhidden over hidden, whole over partial); equal ones
                    # are averaged
                    n = tr.observations if quality == mine else 0
                    w = 1.0 / (n + 1)
                    tr.grasp_point = (1 - w) * tr.grasp_point + w * d.grasp_point
                    tr.top_z = (1 - w) * tr.top_z + w * d.top_z
                    tr.footprint = d.footprint if n == 0 else tr.footprint
                    tr.partial, tr.occluded = d.partial, d.occluded
                elif tr.state == TrackState.CLAIMED and quality > mine:
                    # claimed, its grasp point stays where the claimant is going; what it covers is what a
                    # better view shows (the planner carries it with that size)
                    tr.footprint, tr.partial, tr.occluded = d.footprint, d.partial, d.occluded
                if quality == mine == 1 and tr.state in ACTIVE:
                    # two views cut at their borders: each shows part of it, so it is at least as big as both.
                    # Why: five robots round the pack each saw part of the cover; the first view (50 cm of its
                    # 66) was claimed at once, the planner carried a cover 16 cm short, and an arm came down on
                    # the real one
                    tr.footprint = footprint_union(tr.footprint, d.footprint, d.top_hull_xy)
                tr.observations += 1
                tr.last_seen = t
                tr.stale = False
                # seen again, whole or from home: no longer a guess. Seen in part from a passing pose again (a
                # robot waiting there looks again and again), it is the same guess (generated:214)
                tr.provisional = tr.provisional and passing and d.partial
                tr.confidence = max(tr.confidence, d.score)
                tr.cameras.add(d.camera)
                tr.misses = 0
            seen_ids.add(tr.id)
            touched.append(tr)
        self._supersede_pieces([tr for tr in touched if _view_quality(tr) == 2])
        if view_check is not None:
            for tr in list(self.tracks.values()):
                if tr.state == TrackState.DETECTED and tr.id not in seen_ids and view_check(tr):
                    tr.misses += 1
                    if tr.misses >= self.misses_to_lose:
                        tr.state = TrackState.LOST
        self.version += 1
        return touched

    def _supersede_pieces(self, whole: list[Track]) -> None:
        """Two objects do not share one top face: a track of another class lying level with one just seen
        whole (within ``LEVEL_M``) and mostly inside its footprint is a piece of it, misread (the corner of a
        leaf cell beside an arm, taken for a plate, was picked and put in the plate bin). It is dropped."""
        if not whole:
            return
        candidates = [o for o in self.active() if o.state == TrackState.DETECTED]  # once per look, not per track
        for tr in whole:
            area = tr.footprint[2] * tr.footprint[3]
            for o in candidates:
                if (o.state == TrackState.DETECTED and o.object_class != tr.object_class and abs(o.top_z - tr.top_z) <= LEVEL_M
                        and o.footprint[2] * o.footprint[3] < area and footprint_overlap(o, tr) >= 0.5):
                    o.state = TrackState.LOST

    def _link_pieces(self, tr: Track, seen_empty) -> None:
        """A new track seen only in part and an older one seen only in part, of one class and level, may be one
        object seen twice, each view cut at its image's border or by an arm. Why: two robots side by side, each
        seeing a strip of the cover from home, made two tracks of it 13 cm apart; each robot claimed one and
        both lifted the cover. Unless this look sees empty space between them, the two are linked
        (``maybe_same``): no robot claims one while another has claimed the other, and when one is lifted the
        other waits for a fresh look (one that finds it gone, or finds it). Not merged: if they are two objects
        after all, a merged track would put the cup on the gap between them; a link costs a little waiting."""
        for o in self.active():
            if (o.id != tr.id and o.object_class == tr.object_class and o.partial and abs(o.top_z - tr.top_z) <= ASSOCIATE_LEVEL_M
                    and not (seen_empty is not None and _gap_seen(tr, o, seen_empty))):
                tr.maybe_same.add(o.id)
                o.maybe_same.add(tr.id)

    def extent(self, tr: Track) -> tuple:
        """The footprint a pick of ``tr`` must allow for: its own, grown over every active track it may be one
        object with (``maybe_same``). Why: on generated:102 with four robots, two views each showed part of the
        cover; ur10_1's pick of the piece 8 cm short of ur10_2's side checked its lift against that piece, and the
        real cover, once on the cup, came 2.9 cm from ur10_2's arm at home (a protective stop; the same with
        oracle perception)."""
        fp = tr.footprint
        for i in sorted(tr.maybe_same):
            o = self.tracks.get(i)
            if o is not None and o.state in ACTIVE:
                fp = footprint_union(fp, o.footprint)
        return fp

    def claimed_with(self, tr: Track, robot: str) -> bool:
        """Another robot has claimed a track that may be ``tr``'s object (``maybe_same``)."""
        return any(self.tracks[i].state == TrackState.CLAIMED and self.tracks[i].owner != robot for i in tr.maybe_same)

    def _found_again(self, tr: Track, radius_m: float = 0.15) -> None:
        """A new track of a missing object's class near where it fell: that object is found again."""
        near = [(float(np.linalg.norm(xy - tr.grasp_point[:2])), k) for k, (cls, xy) in self.missing.items() if cls == tr.object_class]
        near = [x for x in near if x[0] <= radius_m]
        if near:
            del self.missing[min(near)[1]]

    def _associate(self, d: Detection) -> Track | None:
        best, best_score = None, 0.0
        probe = Track(0, d.object_class, d.grasp_point, d.footprint, d.top_z, 0, 0, 0)
        for tr in self.active():
            if tr.object_class != d.object_class or abs(tr.top_z - d.top_z) > ASSOCIATE_LEVEL_M:
                continue
            ov = footprint_overlap(tr, probe)
            if ov > 0.3 and ov > best_score:
                best, best_score = tr, ov
        return best

    def felt_nothing(self, track_id: int, radius_m: float) -> None:
        """A cup came down where the track says its top face is and felt nothing: the track is wrong and is lost.
        A detection there again (its centre within ``radius_m``, its top level with it) is the same mistake and
        is refused; an object there would have touched the cup's face. Why: on generated:139 learned perception
        kept seeing a patch where nothing was; each look made a fresh track of it and the two robots came down on
        it every 3 s after the last object was out, until the watchdog."""
        tr = self.tracks[track_id]
        self.felt_empty.append((np.array([tr.grasp_point[0], tr.grasp_point[1], tr.top_z]), radius_m))
        self.set_state(track_id, TrackState.LOST)

    def _felt_empty(self, d: Detection) -> bool:
        return any(math.dist(d.grasp_point[:2], p[:2]) <= r and abs(d.top_z - p[2]) <= LEVEL_M for p, r in self.felt_empty)

    def reclassify(self, track_id: int, object_class: str, size: tuple[float, float]) -> None:
        """The held track is of ``object_class`` after all (it weighs as one: ``perception.payload``), and as big
        as ``size`` (long, short side) at most: what was seen of it was a piece, its footprint was the piece's."""
        tr = self.tracks[track_id]
        _, _, sx, sy, yaw = tr.footprint
        tr.object_class = object_class
        tr.footprint = (float(tr.grasp_point[0]), float(tr.grasp_point[1]), max(size[0], sx, sy), max(size[1], min(sx, sy)), yaw)
        tr.weighed = True
        self.version += 1

    def set_state(self, track_id: int, state: TrackState, owner: str | None = None) -> None:
        tr = self.tracks[track_id]
        if state == TrackState.GRASPED:
            tr.footprint = self.extent(tr)  # what it may be one object with comes up with it, as far as anyone knows
            self.shadows[tr.id] = Shadow(tr.footprint, tr.top_z - SHADOW_BELOW_TOP_M)
            for i in tr.maybe_same:  # perhaps lifted with it: look before taking it
                self.tracks[i].stale = True
            # what it covered was seen only in part (a side face under it): that view says little about
            # where its top face is, so nobody picks it before a fresh look
            support = self.floor_z
            for o in self.active():
                if o.id != tr.id and o.top_z < tr.top_z - 0.002 and footprint_overlap(o, tr) > 0.02:
                    o.stale = True
                    support = max(support, o.top_z)
            tr.height_m = tr.top_z - support
        tr.state = state
        tr.owner = owner
        self.version += 1
