"""The simulator's side of fault injection: where the world asks the injector and what a fault does to it.

- ``FaultyPerception`` wraps the perception model: per object and look a detection may be missed, and every
  grasp point gets a horizontal error.
- ``FaultRuntime.before_tick`` (called by the executor before each tick) lets a held object slip off the cup on
  its way out of the pack (it falls where it is, and the world model marks it lost until a look finds it
  again), and takes a robot out of service at its time (it takes no new work, its claims,
  zones and pick corridor are given back, the motion it committed runs to its end, and the coordinator never
  asks it to yield again). What it holds falls only where a slip may (flat on clear floor), onto the tray's walls
  (a cover) or outside the tray; where it would land on the pack, or in a bin of another class, the cup keeps
  it.
- ``FaultRuntime.report`` fills in each fault's outcome from ground truth at the end.

Recovery is not here: the trees do it (docs/trees.md, "Faults and recovery").
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, Callable

import numpy as np

from bt_disasm.config import SHOULDER_Z_M, UR10_REACH_M, CellConfig, PackConfig, reach_report
from bt_disasm.worldmodel import Track, TrackState

from .injector import FaultInjector

if TYPE_CHECKING:
    from bt_disasm.services import Services

SLIP_GAP_M = 0.004  # a slipping object leaves the cup this far below it (it does not start in contact)
TRAY_INSET_M = 0.03  # a slip happens over the tray, at least this far inside its outer edge
CLEAR_AROUND_M = 0.04  # ... where the floor is clear this far round the object's footprint


class FaultyPerception:
    """Detections of the wrapped perception with dropouts and pose noise; everything else passes through."""

    def __init__(self, inner: Any, injector: FaultInjector, world: Any, ws_min: np.ndarray, ws_max: np.ndarray):
        self.inner, self.injector, self.world = inner, injector, world
        self.ws_min, self.ws_max = ws_min, ws_max

    def __getattr__(self, name: str) -> Any:
        return getattr(self.inner, name)

    def detect(self, image) -> list:
        inj = self.injector
        out = []
        for d in self.inner.detect(image):
            g = d.grasp_point
            if np.any(g < self.ws_min) or np.any(g > self.ws_max):
                out.append(d)  # in a bin or in the air: the world model ignores it anyway
                continue
            if inj.drops_detection():
                inj.record("detect", self.world.time, image.robot, self._object_at(g), f"missed by {image.robot}'s look")
                continue
            if inj.spec.noise_mm:
                e = inj.noise_xy_m()
                d.grasp_point = d.grasp_point + np.array([e[0], e[1], 0.0])
                cx, cy, sx, sy, yaw = d.footprint
                d.footprint = (cx + float(e[0]), cy + float(e[1]), sx, sy, yaw)
            out.append(d)
        return out

    def _object_at(self, point: np.ndarray) -> str | None:
        return object_at(self.world, point)


def object_at(world: Any, point: np.ndarray, object_class: str | None = None) -> str | None:
    """The object (not removed, of ``object_class`` if given) nearest a detection or track within 10 cm:
    ground truth, for the fault log and the report only."""
    best, best_d = None, 0.1
    for name, o in world.objects.items():
        if o.removed or (object_class is not None and o.spec.object_class != object_class):
            continue
        d = float(np.linalg.norm(world.object_pose(name)[0][:2] - point[:2]))
        if d < best_d:
            best, best_d = name, d
    return best


class FaultRuntime:
    """Applies slips and robot-downs to the world once a tick, and writes the report's ``faults`` block."""

    def __init__(self, services: Services, injector: FaultInjector, dt: float):
        self.sv, self.injector, self.dt = services, injector, dt
        self.dropped_outside: list[str] = []  # dropped where no camera looks (by a robot going down)
        self.kept_by_down: dict[str, str] = {}  # robot gone down -> what its cup kept (it would have landed on the pack)
        self.deferred_drops: dict[str, float] = {}  # robot gone down -> when its committed motion ends (then it lets go)
        self.down_records: dict[str, Any] = {}  # robot gone down -> its fault record

    @classmethod
    def attach(cls, services: Services, injector: FaultInjector, dt: float) -> FaultRuntime:
        """Wire ``injector`` into a run's services: the grippers and the perception ask it from now on."""
        services.faults = injector
        for g in services.grippers.values():
            g.faults = injector
        m = services.model
        if injector.spec.detect > 0:
            # a track is dropped only after a streak of misses less likely than 1 in 1000 from the known miss rate:
            # else a missed cover leaves what it covers looking free, and a cup comes down on the cover
            m.confirm_new = True
            m.misses_to_lose = max(m.misses_to_lose, min(10, math.ceil(math.log(1e-3) / math.log(injector.spec.detect)) if injector.spec.detect < 1 else 10))
        services.perception = FaultyPerception(services.perception, injector, services.world, m.ws_min, m.ws_max)
        return cls(services, injector, dt)

    def left_to_down(self) -> list[str]:
        """The objects the robots still up have left because only downed robots stand in their way (ground
        truth behind the tracks, for the report)."""
        return objects_left(self.sv, self.sv.coordinator.left_to_down)

    # ------------------------------------------------------------------ every tick
    def before_tick(self) -> None:
        sv, inj = self.sv, self.injector
        now = sv.world.time
        for robot in inj.due_down(now):
            self._robot_down(robot, now)
        for robot, t in list(self.deferred_drops.items()):
            if now >= t:
                del self.deferred_drops[robot]
                f = self.down_records[robot]
                f.detail += "; at its end" + self._let_go(robot, now)
                sv.log("ERROR", str(f))
        for robot, s in list(inj.pending_slips.items()):
            if sv.grippers[robot].held != s.object:
                inj.pending_slips.pop(robot)  # dropped in its bin (or lost otherwise) before it could slip
                continue
            if self._slips_now(robot, s.object, now >= s.not_before):
                f = inj.slipped(robot, now, "over the tray")
                self._drop_held(robot, now, onto_floor=True)
                sv.log("WARN", str(f))

    def _slips_now(self, robot: str, obj: str, due: bool) -> bool:
        """Over the tray and clear of the pack, and due or about to leave the tray (the last chance to fall
        where a camera can find it again)."""
        sv = self.sv
        pos, _ = sv.world.object_pose(obj)
        spec = sv.world.objects[obj].spec
        bottom = pos[2] - max(spec.size) / 2
        if not sv.pack.over_tray(pos[0], pos[1], -TRAY_INSET_M) or bottom < sv.pack.tray_top_z + 0.01:
            return False
        if not self._floor_below(obj, bottom):
            return False
        # the cup must not come down after the falling object in the next few ticks (it would push it)
        ts = sv.world.time + self.dt * np.arange(0, 8)
        kin = sv.motion.scene.arms[robot].kin
        tool = np.array([kin.tool_pose(q)[:3, 3] for q in sv.world.robots[robot].controller.q_many(ts)])
        if np.any(tool[1:, 2] < tool[0, 2] - 0.002):
            return False
        if due:
            return True
        x, y = tool[2, :2]
        return not sv.pack.over_tray(x, y, -TRAY_INSET_M)

    def _spans_tray(self, obj: str) -> bool:
        """Is the object at least as large as the tray's inside both ways (a cover)? It cannot fall in."""
        fx, fy = sorted(self.sv.world.objects[obj].spec.footprint, reverse=True)
        t = self.sv.pack.tray
        ix, iy = sorted((t.outer[0] - 2 * t.wall, t.outer[1] - 2 * t.wall), reverse=True)
        return fx >= ix and fy >= iy

    def _floor_below(self, obj: str, bottom: float) -> bool:
        """Nothing but the tray's floor under the held object's footprint: it would land flat, where a look can
        find it and a cup take it again (this fault model's rule; landing at a tilt on the pack is another fault)."""
        from bt_disasm.sim._pybullet import p

        w = self.sv.world
        o = w.objects[obj]
        pos, orn = w.object_pose(obj)
        R = np.array(p.getMatrixFromQuaternion(orn.tolist())).reshape(3, 3)
        fx, fy = o.spec.footprint
        floor_z = self.sv.pack.origin[2] + self.sv.pack.tray.floor
        starts, ends = [], []
        # the footprint and CLEAR_AROUND_M round it, every ~2 cm: landing beside another object, a cup coming
        # down on it could seal on the neighbour's side instead (a different fault)
        hx, hy = fx / 2 + CLEAR_AROUND_M, fy / 2 + CLEAR_AROUND_M
        for sx in np.linspace(-hx, hx, max(3, int(np.ceil(2 * hx / 0.02)) + 1)):
            for sy in np.linspace(-hy, hy, max(3, int(np.ceil(2 * hy / 0.02)) + 1)):
                xy = pos[:2] + (R[:2, :2] @ np.array([sx, sy]))
                starts.append([xy[0], xy[1], bottom - 0.002])
                ends.append([xy[0], xy[1], floor_z - 0.01])
        for hit in p.rayTestBatch(starts, ends, physicsClientId=w.client):
            body, z = hit[0], hit[3][2]
            if body != w.static_body or z > floor_z + 0.002:
                return False
        return True

    def _drop_held(self, robot: str, now: float, onto_floor: bool = False) -> str | None:
        """What ``robot`` holds falls from where it is; its track is lost until a look finds it again.
        ``onto_floor`` (a slip, with clear floor below): it lands at once, flat, on the tray's floor straight below
        (a thin plate falling that far would pass through the floor in one physics step)."""
        sv = self.sv
        name = sv.grippers[robot].release()
        if name is None:
            return None
        from bt_disasm.sim._pybullet import p

        body = sv.world.objects[name].body
        pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=sv.world.client)
        z = pos[2] - SLIP_GAP_M
        if onto_floor:
            spec = sv.world.objects[name].spec
            z = sv.pack.origin[2] + sv.pack.tray.floor + spec.half_height + 0.001
        p.resetBasePositionAndOrientation(body, [pos[0], pos[1], z], orn, physicsClientId=sv.world.client)
        sv.motion.scene.detach(robot)
        # where the cup was says whether it fell into the tray, where a look can find it again
        in_tray = sv.pack.over_tray(pos[0], pos[1])
        if not in_tray:
            self.dropped_outside.append(name)
        for tr in sv.model.tracks.values():
            if tr.state == TrackState.GRASPED and tr.owner == robot:
                sv.model.set_state(tr.id, TrackState.LOST, None)
                if in_tray:
                    sv.model.missing[tr.id] = (tr.object_class, np.array(pos[:2], dtype=float))
        return name

    def _robot_down(self, robot: str, now: float) -> None:
        sv = self.sv
        # it takes no new work from now, but the motion it has committed runs to its end (a stop in mid-motion
        # would break the plans the others timed against that motion: they would drive into an arm that is no
        # longer where it said it would be). What it holds falls where it is, with this fault model's rule for
        # slips: over the pack it falls only where it lands flat (on clear floor, or a cover on the tray's walls); where it
        # would land on the pack (tilted on a stack, where no cup can take it again) the vacuum keeps it
        held = sv.grippers[robot].held
        deferred = held is not None and self._cup_comes_down(robot, now)
        if deferred:
            # the cup would come down after what it let go of: it lets go where its committed motion ends
            self.deferred_drops[robot] = sv.world.robots[robot].controller.busy_until
        what = f", holding {held} to the end of its committed motion" if deferred else self._let_go(robot, now)
        sv.reservations.release_claims(robot, now)
        sv.reservations.release_zones(robot, now, at_home=True)
        sv.motion.scene.release(robot)
        sv.removals.aborted(robot)
        sv.coordinator.robot_down(robot, now)
        self.injector.pending_slips.pop(robot, None)
        f = self.injector.record("robot_down", now, robot, None, f"out of service from t={now:.1f} s" + what)
        self.down_records[robot] = f
        sv.log("ERROR", str(f))

    def _let_go(self, robot: str, now: float) -> str:
        """A robot gone down lets go of what it holds where a slip may fall (flat on clear tray floor), of a
        cover (onto the tray's walls), or outside the tray; elsewhere over the pack, and over a bin of another
        class, its cup keeps it. Returns what happened, for the fault's detail."""
        sv = self.sv
        held = sv.grippers[robot].held
        if held is None:
            return ""
        pos, _ = sv.world.object_pose(held)
        under = sv.cell.bin_at(pos[0], pos[1])
        if under is not None and under.object_class != sv.world.objects[held].spec.object_class:
            # over a bin of another class: let go and it is sorted wrong, where nobody takes it out again
            self.kept_by_down[robot] = held
            return f", still holding {held} (over {under.name}, a bin for {under.object_class})"
        if not sv.pack.over_tray(pos[0], pos[1]) or self._spans_tray(held):
            return f", dropping {self._drop_held(robot, now)}"  # outside the tray, or a cover: it lands on the tray's walls
        if self._floor_below(held, pos[2] - sv.world.objects[held].spec.half_height):
            return f", dropping {self._drop_held(robot, now, onto_floor=True)}"
        self.kept_by_down[robot] = held
        return f", still holding {held}"

    def _cup_comes_down(self, robot: str, now: float) -> bool:
        """Does the motion ``robot`` has committed bring its cup lower than it is now (an arm lowering a
        cover into its bin)? What the cup let go of would fall just ahead of it, and the cup would hit it."""
        ctrl = self.sv.world.robots[robot].controller
        if ctrl.busy_until <= now:
            return False
        kin = self.sv.motion.scene.arms[robot].kin
        ts = np.linspace(now, ctrl.busy_until, max(2, int(np.ceil((ctrl.busy_until - now) / 0.05)) + 1))
        z = np.array([kin.tool_pose(q)[2, 3] for q in ctrl.q_many(ts)])
        return bool(np.any(z[1:] < z[0] - 0.002))

    # ------------------------------------------------------------------ the end of the run
    def report(self, in_right_bin) -> dict:
        """The report's ``faults`` block; ``in_right_bin(name) -> bool`` is ground truth at the end."""
        inj, sv = self.injector, self.sv
        # what no robot still up could take, and was not done before its robot went down
        only_down = [n for n in only_down_can_take(sv.cell, sv.pack, set(inj.down)) if not in_right_bin(n)]
        only_down += [n for n in self.kept_by_down.values() if n not in only_down and not in_right_bin(n)]  # on a down robot's cup
        blocked = [n for n in self.left_to_down() if n not in only_down and not in_right_bin(n)]  # a downed robot is in the way
        dropped = [n for n in self.dropped_outside if not in_right_bin(n)]  # where no camera looks
        under = [n for n in covered_by(sv.pack, only_down + blocked) if n not in only_down + blocked and not in_right_bin(n)]
        left = only_down + blocked + under + [n for n in dropped if n not in only_down + blocked + under]
        down = ", ".join(sorted(inj.down))
        for f in inj.injected:
            if f.kind == "robot_down":
                missed = [o.name for o in sv.pack.objects if o.name not in left and not in_right_bin(o.name)]
                f.outcome = "recovered" if not missed else "not recovered"
                extra = []
                if only_down:
                    extra.append(f"only {down} could take {', '.join(only_down)}")
                if blocked:
                    extra.append(f"the others left {', '.join(blocked)} to {down} (in their way, or out of the others' reach)")
                if under:
                    extra.append(f"under those: {', '.join(under)}")
                if dropped:
                    extra.append(f"dropped outside the tray: {', '.join(dropped)}")
                if missed:
                    extra.append(f"the others did not finish {', '.join(missed)}")
                if extra:
                    f.detail = f.detail.split("; ")[0] + "; " + "; ".join(extra)
            else:
                f.outcome = "recovered" if f.object is not None and in_right_bin(f.object) else "not recovered"
        return faults_block(inj, only_down, dropped, blocked, under)


def faults_block(injector: FaultInjector | None, left: list[str] | None = None, dropped: list[str] | None = None,
                 blocked: list[str] | None = None, under: list[str] | None = None) -> dict:
    """The report's ``faults`` entry (the same keys with no faults injected)."""
    if injector is None:
        return {"spec": None, "injected": [], "summary": {}, "robots_down": {}, "only_down_robots_can_take": [],
                "left_to_down_robots": [], "under_what_down_robots_left": [], "dropped_outside_tray": [], "noisy_detections": 0}
    return {
        "spec": injector.spec.describe(),
        "seed": injector.spec.seed if injector.spec.seed is not None else injector.seed,
        "injected": [f.to_dict() for f in injector.injected],
        "summary": injector.summary(),
        "robots_down": {r: round(t, 3) for r, t in injector.down.items()},
        "only_down_robots_can_take": list(left or []),  # objects no robot still up can reach with a bin of its own
        "left_to_down_robots": list(blocked or []),  # objects the others left: only downed robots stood in their way, or
        # the others failed to reach them from home coordination.down_give_up_tries times
        "under_what_down_robots_left": list(under or []),  # what lies under (or is fastened by) those two kinds
        "dropped_outside_tray": list(dropped or []),  # dropped by a robot going down where no camera looks
        "noisy_detections": injector.noisy_detections,
    }


def covered_by(pack: PackConfig, names: list[str]) -> list[str]:
    """What ``names`` cover, fasten or rest on, directly or through others (the pack file's covers/holds, and
    stacks: an object under another's footprint, its top at the other's bottom)."""
    from bt_disasm.validation.geometry import must_go_before, resting_on

    on, before = resting_on(pack), must_go_before(pack)
    under = {o.name: [n for n, first in before.items() if o.name in first] + on[o.name] for o in pack.objects}

    out: list[str] = []
    todo = list(names)
    while todo:
        for n in under.get(todo.pop(), ()):
            if n not in out and n not in names:
                out.append(n)
                todo.append(n)
    return out


def only_down_can_take(cell: CellConfig, pack: PackConfig, down: set[str], fraction: float = 0.85) -> list[str]:
    """Objects of the pack that no robot still up can reach with a bin for their class (but a downed one could)."""
    if not down:
        return []
    reach = reach_report(cell, pack, fraction)
    out = []
    for o in pack.objects:
        takers = [r for r in reach[o.name] if cell.has_bin(r, o.object_class)]
        if takers and all(r in down for r in takers):
            out.append(o.name)
    return out


def objects_left(sv: Services, left: Callable[[int, list[str]], bool]) -> list[str]:
    """The objects (ground truth behind the active tracks, for the report) whose track ``left(track id, the live
    robots that could take it)`` says nobody will take."""
    reach = sv.cell.coordination.reach_fraction
    out = []
    for tr in sv.model.active():
        if left(tr.id, live_takers(sv, tr, reach)):
            name = object_at(sv.world, tr.grasp_point, tr.object_class)
            if name is not None and name not in out:
                out.append(name)
    return out


def live_takers(sv: Services, track: Track, reach_fraction: float) -> list[str]:
    """The robots that are not down and could reach ``track`` and put it in a bin of their own (none for what
    is on the cup of a robot that went down)."""
    inj = sv.faults
    if inj is not None and track.state == TrackState.GRASPED and track.owner is not None and inj.is_down(track.owner):
        return []
    out = []
    for rc in sv.cell.robots:
        if inj is not None and inj.is_down(rc.name):
            continue
        if not sv.cell.has_bin(rc.name, track.object_class):
            continue
        x, y, z = rc.base_xyz
        if np.linalg.norm(track.grasp_point - np.array([x, y, z + SHOULDER_Z_M])) <= reach_fraction * UR10_REACH_M:
            out.append(rc.name)
    return out


def live_robot_can_take(sv: Services, track: Track, reach_fraction: float) -> bool:
    """Is ``track`` still work for the robots that are up? Not if none can reach it with a bin of its own, nor
    if every one that could has left it (only downed robots stand in its way, or it has given it up until
    something is removed)."""
    takers = live_takers(sv, track, reach_fraction)
    return bool(takers) and not sv.coordinator.left_by_all(track.id, takers)


def live_work(sv: Services, model: Any, tracks: list[Track], reach_fraction: float) -> list[Track]:
    """Those of ``tracks`` that are still work for the robots that are up: not what only downed robots can take
    or stand in the way of, nor what lies only under such tracks (nobody will lift those off it): on top of it,
    or, for a track seen only in part past something higher, beside it within the camera's parallax."""
    work = [t for t in tracks if live_robot_can_take(sv, t, reach_fraction)]
    gone = {t.id for t in tracks} - {t.id for t in work}
    cam = sv.cell.camera
    tan_view = math.hypot(cam.width, cam.height) / 2 / cam.fy  # the widest ray of the camera's view
    changed = bool(gone)
    while changed:
        changed = False
        for t in list(work):
            over = model.covering(t) + (hidden_behind(t, model.active(), tan_view) if t.occluded else [])
            if over and all(o.id in gone for o in over):
                work.remove(t)
                gone.add(t.id)
                changed = True
    return work


def hidden_behind(track: Track, others: list[Track], tan_view: float) -> list[Track]:
    """The tracks higher than ``track`` that may hide the rest of it from a camera looking down: their
    footprints come within the parallax of the height between them (a ray past a top edge ``dz`` higher reaches
    ``track``'s top up to ``dz * tan_view`` farther out)."""
    from bt_disasm.planning.parking import dist_to_polygon

    mine = track.corners()
    out = []
    for o in others:
        dz = o.top_z - track.top_z
        if o.id == track.id or dz <= 0.002:
            continue
        theirs = o.corners()
        gap = min(min(dist_to_polygon(c, theirs) for c in mine), min(dist_to_polygon(c, mine) for c in theirs))
        if gap <= dz * tan_view:
            out.append(o)
    return out


def build_faults(cell: CellConfig, override_text: str | None, seed: int) -> FaultInjector | None:
    """The injector for a run (the cell's ``faults:`` with ``--faults`` on top), or None when nothing is to be
    injected; a spec naming a robot the cell lacks is a ConfigError (exit 2)."""
    from bt_disasm.config import ConfigError

    from .spec import FaultSpecError, merged

    try:
        spec = merged(cell.faults, override_text)
    except FaultSpecError as e:
        raise ConfigError(str(e)) from None
    names = [r.name for r in cell.robots]
    for d in spec.robot_down:
        if d.robot not in names:
            import difflib

            near = difflib.get_close_matches(d.robot, names, 1)
            hint = f" (did you mean '{near[0]}'?)" if near else ""
            raise ConfigError(f"faults: robot_down names '{d.robot}', which is not in cell {cell.name}{hint}; robots: {', '.join(names)}")
    return FaultInjector(spec, seed) if spec.active else None
