"""The episode executor: build the world from a cell and a pack, load a tree, tick it in sim time.

Each tick: ``tree.tick()`` -> ``world.step(dt)`` (the safety monitor runs at every physics step) ->
recording. Stops on tree SUCCESS/FAILURE or at the sim-time limit. Planning happens inside ticks in wall
time and is not charged to sim time.
"""

from __future__ import annotations

import dataclasses
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np
import py_trees

from . import behaviours as _behaviours  # noqa: F401  (importing registers the node types)
from .config import CellConfig, PackConfig
from .coordination import Coordinator
from .coordination.bounds import critical_path_s, must_go_first
from .monitor import SafetyMonitor
from .perception.frames import FrameDetections
from .perception.oracle import OraclePerception
from .planning.motion import MotionOptions, MotionService
from .planning.ompl_planner import PlannerOptions
from .planning.scene import PlanningScene
from .reservations import Reservations
from .resources import resolve_named
from .services import Services
from .treefile import build_tree, parse_tree_file
from .worldmodel import TrackState, TrayGate, WorldModel, inside_footprint

NEVER_SEEN_LEVEL_M = 0.01  # a track this close in height to an object's top face, over its centre, was a sighting of it


@dataclass
class RunOptions:
    tree: str = "disassembly"
    cell: str = "ur10_x2"
    pack: str = "nissan_env200"
    planner: str | None = None
    seed: int = 0
    perception: str | None = None
    weights: str | None = None  # learned perception's weights (None: the cell's perception_weights, else the shipped ones)
    velocity_scaling: float | None = None
    acceleration_scaling: float | None = None
    time_limit_s: float = 1200.0
    rrd: Path | None = None
    gui: bool = False
    camera_every: int = 1
    overrides: dict[str, str] = field(default_factory=dict)  # tree parameters (--set name=value)
    plugins: tuple[str, ...] = ()  # extra behaviour modules (--plugin)
    include_paths: tuple[str, ...] = ()
    stall_s: float | None = None  # the no-progress watchdog (None: the cell's coordination.stall_s)
    charge_compute: bool = False  # measured planning and perception time delays the robot's next move (sim time)
    faults: str | None = None  # --faults text, on top of the cell's faults: block (None: the cell's; "none": no faults)


@dataclass
class TickInfo:
    tick: int
    sim_time: float
    removed: int
    total: int


class Episode:
    """One disassembly run. ``run()`` returns the report dict."""

    def __init__(self, opts: RunOptions, on_tick: Callable[[TickInfo], None] | None = None):
        self.t_init = time.perf_counter()
        self.opts = opts
        self.on_tick = on_tick
        self.on_report: Callable[[dict], None] | None = None  # called with the report before the recording closes
        self.stop_reason: str | None = None  # set (e.g. by a signal handler) to end the run at the next tick
        self.downed: set[str] = set()  # robots taken out of the run from outside (the fault injector's are added)
        from .validation import cell_pack_warnings, load_run_inputs

        self.cell: CellConfig
        self.pack: PackConfig
        self.cell, self.pack = load_run_inputs(opts)  # options and files, every problem at once, before any world
        self.warnings = [str(d) for d in cell_pack_warnings(self.cell, self.pack)]  # printed by the CLI, in the report
        self.tree_file = resolve_named(opts.tree, "trees")
        if opts.perception:
            self.cell = dataclasses.replace(self.cell, perception=opts.perception)
        weights = opts.weights or self.cell.perception_weights
        self.weights = str(Path(weights).resolve()) if weights is not None and self.cell.perception == "learned" else None
        if self.cell.perception not in ("oracle", "learned"):
            raise ValueError(f"perception '{self.cell.perception}' is unknown (available: oracle, learned)")
        py_trees.blackboard.Blackboard.clear()
        # build the tree first: a bad tree file must fail before any simulation starts
        self.robot_names = [r.name for r in self.cell.robots]
        from .treefile.plugins import extended_registry

        registry = extended_registry(plugins=opts.plugins)
        from .treefile.validate import tree_warnings

        doc = parse_tree_file(self.tree_file, self.robot_names, opts.include_paths)
        root = build_tree(doc, registry, overrides=opts.overrides)
        self.warnings += [str(d) for d in tree_warnings(doc)]
        from .treefile.ticking import LeanBehaviourTree

        self.tree = LeanBehaviourTree(root)  # py_trees' tree, less a per-tick walk that nothing uses

        from .sim.camera import RGBDCamera
        from .sim.gripper import VacuumGripper
        from .sim.world import World

        from .faults.runtime import build_faults

        injector = build_faults(self.cell, opts.faults, opts.seed)  # a bad --faults fails before the world is built
        self.world = World(self.cell, self.pack, gui=opts.gui)
        w = self.world
        oz, sz = self.pack.origin[2], self.pack.tray.outer[2]
        (x0, y0), (x1, y1) = self.pack.tray_bounds()
        model = WorldModel((x0, y0, oz), (x1, y1, oz + sz + 0.03), tray=TrayGate.from_pack(self.pack),
                           floor_z=oz + self.pack.tray.floor)
        scene = PlanningScene(
            w.fixtures,
            [(r.name, r.base_xyz, r.base_yaw, r.home_q) for r in self.cell.robots],
            floor_z=oz + self.pack.tray.floor,
        )
        planner = opts.planner or self.cell.planner
        # bound every query by validity checks, not wall time, so the same seed gives the same plan on any
        # machine under any load (a query that fails by timing out would otherwise fail or not by CPU speed);
        # asymptotically optimal planners use their whole budget, so theirs is smaller. The wall-time limit is
        # only a backstop. PRM/PRMstar terminate on a helper thread and can only be timed.
        ao = planner in ("RRTstar", "BITstar", "InformedRRTstar", "SORRTstar", "PRMstar", "AORRTC", "FMT", "BFMT")
        checks = None if planner in ("PRM", "PRMstar") else (3000 if ao else 10000)
        popts = PlannerOptions(planner=planner, time_limit_s=5.0 if ao or checks else 0.5, attempts=2, max_validity_checks=checks)
        mopts = MotionOptions(
            planner=popts,
            velocity_scaling=self.cell.velocity_scaling if opts.velocity_scaling is None else opts.velocity_scaling,
            acceleration_scaling=self.cell.acceleration_scaling if opts.acceleration_scaling is None else opts.acceleration_scaling,
            acceleration_rad_s2=self.cell.acceleration_rad_s2,
            safety_distance_m=self.cell.safety_distance_m,
        )
        motion = MotionService(w, scene, model, mopts, seed=opts.seed)
        params = self.cell.coordination if opts.stall_s is None else self.cell.coordination.replace(stall_s=opts.stall_s)
        coordinator = Coordinator(params, tuple(self.robot_names))
        robot_bodies = {r.body for r in w.robots.values()}
        if self.cell.perception == "learned":
            from .perception.lazy import LazyLearnedPerception

            from .perception.levels import TrayLevels

            perception = LazyLearnedPerception(robot_bodies=robot_bodies, threads=1, weights=self.weights,  # torch at the first look
                                               tray=TrayLevels.of_pack(self.pack))
        else:
            perception = OraclePerception({o.body: o.spec.object_class for o in w.objects.values()}, robot_bodies)
        self.services = Services(
            world=w,
            cell=self.cell,
            pack=self.pack,
            model=model,
            motion=motion,
            reservations=Reservations(model, {z.name: z for z in self.pack.zones}),
            # a frame nothing in view changed since is reused, and so are its detections; not when perception's
            # time is charged to the robots (a real camera's new frame costs its detection again)
            cameras={n: RGBDCamera(w, n, self.cell.camera, reuse_frames=not opts.charge_compute) for n in self.robot_names},
            grippers={n: VacuumGripper(w, n) for n in self.robot_names},
            perception=perception if opts.charge_compute else FrameDetections(perception),
            coordinator=coordinator,
        )
        motion.on_commit = coordinator.committed
        for text in self.warnings:
            self.services.log("WARN", text)
        from .probe import EpisodeProbe

        self.probe = EpisodeProbe(self.services, self.robot_names, charge_compute=opts.charge_compute)
        self.faults = None
        if injector is not None:
            from .faults.runtime import FaultRuntime

            self.faults = FaultRuntime.attach(self.services, injector, 1.0 / self.cell.tick_hz)
        bb = py_trees.blackboard.Client(name="executor")
        bb.register_key("/objects", access=py_trees.common.Access.WRITE)
        bb.set("/objects", model)  # the shared object list, as the paper's planner shares its ModelState list
        self.monitor = SafetyMonitor(w, self.cell.safety_distance_m)
        w.on_physics_step = self.monitor
        self.planner = planner
        self.tree.setup(services=self.services)
        self.recorder = None
        if opts.rrd is not None:
            from .recording.episode import EpisodeRecorder

            self.recorder = EpisodeRecorder(opts.rrd, self, recording_id=f"{self.tree_file.stem}-seed{opts.seed}-{uuid.uuid4().hex[:8]}")

    def run(self) -> dict:
        from .gctuning import fewer_collections

        with fewer_collections():  # less CPU in the cyclic collector; nothing the episode computes changes
            return self._run()

    def _run(self) -> dict:
        w = self.world
        dt = 1.0 / self.cell.tick_hz
        t_wall = time.perf_counter()
        tick = 0
        status = py_trees.common.Status.INVALID
        prev_tool = {n: w.link_pose(n, "tool_link")[0] for n in self.robot_names}
        self.executed: dict[str, list[np.ndarray]] = {n: [prev_tool[n]] for n in self.robot_names}
        self.path_total = {n: 0.0 for n in self.robot_names}
        total = len(self.pack.objects)
        self.time_use = {n: {"busy_s": 0.0, "waiting_s": 0.0, "idle_s": 0.0} for n in self.robot_names}
        workers = dict(zip(self.robot_names, self.tree.root.children)) if len(self.tree.root.children) == len(self.robot_names) else {}
        n_stops = 0
        self.stall: dict | None = None
        coordinator = self.services.coordinator
        self.end = "tree"
        probe = self.probe
        probe.start(workers)
        while True:
            t_tick = time.perf_counter()
            if self.faults is not None:
                self.faults.before_tick()
            self.tree.tick()
            probe.ticked(t_tick)
            status = self.tree.root.status
            removed = sum(o.removed for o in w.objects.values())  # only Drop (in the tick) changes it
            self._coordinate(coordinator, removed)
            if self.recorder is not None:
                with probe.timing("recording"):
                    self.recorder.after_tick(tick)
            if status in (py_trees.common.Status.SUCCESS, py_trees.common.Status.FAILURE):
                break
            if coordinator.stalled(w.time):
                self.stall = coordinator.stall_report(w.time, self._tips(workers))
                awaiting = len(self.services.model.awaiting_look())
                if awaiting:  # work only a look can make: the waits say nothing of it
                    self.stall["awaiting_look"] = awaiting
                    self.stall["message"] += (f"; {awaiting} place(s) await a fresh look (where a lifted object lay, a track to "
                                              "be seen again): a robot must look from where it sees them, as from home")
                self.services.log("ERROR", f"stall: {self.stall['message']}")
                status = py_trees.common.Status.FAILURE
                self.end = "stall"
                break
            if self.stop_reason is not None:
                self.services.log("WARN", f"run stopped: {self.stop_reason}")
                self.end = "interrupted"
                break
            if w.time >= self.opts.time_limit_s:
                self.end = "time limit"
                break
            t_before = w.time
            probe.sample(t_before, dt)
            with probe.timing("physics"):
                w.step(dt)
            tick += 1
            for n in self.robot_names:  # what each robot did during this tick
                use = self.time_use[n]
                if w.robots[n].controller.moving_at(t_before):
                    use["busy_s"] += dt
                elif n in workers and workers[n].status == py_trees.common.Status.RUNNING:
                    use["waiting_s"] += dt
                else:
                    use["idle_s"] += dt
            for ts, victim, other, d in self.monitor.protective_stops[n_stops:]:
                self.services.log("WARN", f"protective stop: {victim} held (separation {d:.3f} m to {other})")
            n_stops = len(self.monitor.protective_stops)
            for n in self.robot_names:
                pos = w.link_pose(n, "tool_link")[0]
                d = float(np.linalg.norm(pos - prev_tool[n]))
                prev_tool[n] = pos
                if d > 1e-6:
                    self.path_total[n] += d
                    self.executed[n].append(pos)
                    self.services.removals.travelled(n, d)
                holding = self.services.grippers[n].held is not None
                if self.services.reservations.holders:
                    self.services.reservations.release_on_exit(n, holding, self._link_points(n), w.time)
            if self.on_tick is not None:
                self.on_tick(TickInfo(tick, w.time, removed, total))
        self.wall_time_s = time.perf_counter() - t_wall
        self.ticks = tick
        self.final_status = status
        report = self.report()
        probe.activity_into(report, self.recorder)
        if self.on_report is not None:  # the report is out before the recording is closed, and never waits on it
            self.on_report(report)
        if self.recorder is not None:
            try:
                with probe.timing("recording"):
                    self.recorder.close(report)
            except OSError as e:
                report["recording_error"] = f"{self.opts.rrd}: {e.strerror or e}"
        probe.finish(report, self.t_init)
        if self.on_report is not None:  # again, whole: the wall-time breakdown counts the recording's close
            self.on_report(report)
        return report

    def _coordinate(self, coordinator: Coordinator, removed: int) -> None:
        """Tell the coordinator what it cannot see for itself (which arms are at rest, which hold nothing,
        how many objects are out) and log what it decides."""
        w, now = self.world, self.world.time
        at_rest = {n for n, r in w.robots.items() if r.controller.busy_until <= now}
        hands_free = {n for n in self.robot_names if self.services.grippers[n].held is None}
        for text in coordinator.update(now, at_rest, hands_free, removed):
            self.services.log("INFO", f"coordinator: {text}")

    def _given_up(self) -> list[str]:
        """The objects that every robot able to take them has given up until something is removed: no robot
        found a way to reach them, again and again."""
        from .faults.runtime import objects_left

        sv, c = self.services, self.services.coordinator
        if not c.holdoffs.given_up:
            return []
        return objects_left(sv, lambda i, takers: i not in c.held_down and c.left_by_all(i, takers))  # held down: _held_down

    def _held_down(self) -> list[str]:
        """The objects a cup sealed on that would not come up, since the last removal (ground truth names)."""
        model = self.services.model
        names = (model.tracks[i].object_name for i in sorted(self.services.coordinator.held_down) if i in model.tracks)
        return [n for n in names if n is not None]

    def _never_seen(self) -> list[str]:
        """The objects still in place that no track ever lay on (ground truth, for the report only): no track's
        footprint holds the centre of the object's top face, level with it (1 cm)."""
        tracks = list(self.services.model.tracks.values())
        out = []
        for spec in self.pack.objects:
            obj = self.world.objects[spec.name]
            if obj.removed:
                continue
            (x, y, z), _ = self.world.object_pose(spec.name)
            top = z + spec.half_height
            if not any(abs(t.top_z - top) <= NEVER_SEEN_LEVEL_M and inside_footprint(t.footprint, x, y) for t in tracks):
                out.append(spec.name)
        return out

    def _tips(self, workers: dict) -> dict[str, str]:
        """Where each robot's tree stands: its deepest running node and what that node says, what it holds, and
        its last warning."""
        out = {}
        for n, root in workers.items():
            tip = root.tip()
            text = f"{tip.name}: {tip.feedback_message}" if tip is not None else str(root.status.value)
            held = self.services.grippers[n].held
            if held is not None:
                text += f"; holding {held}"
            warns = [t for _, lvl, t in self.services.events if lvl == "WARN" and t.startswith(f"{n}/")]
            if warns:
                text += f"; last warning: {warns[-1].split(': ', 1)[-1]}"
            out[n] = text
        return out

    def _link_points(self, robot: str) -> np.ndarray:
        return self.world.link_poses(robot)[0]

    # ------------------------------------------------------------------ report
    def object_in_bin(self, name: str) -> str | None:
        """The bin that holds object ``name`` now (ground truth), or None: one that went through the bin's floor
        (its centre below the table's top) is in none."""
        pos, _ = self.world.object_pose(name)
        b = self.cell.bin_at(pos[0], pos[1])
        return b.name if b is not None and 0.0 <= pos[2] <= b.size[2] + 0.02 else None

    def report(self) -> dict:
        sv = self.services
        w = self.world
        bins = {b.name: b for b in self.cell.bins}
        by_name = sv.removals.by_name()
        objects = []
        for spec in self.pack.objects:
            rec = by_name.get(spec.name)
            in_bin = self.object_in_bin(spec.name)
            done = rec is not None and rec.t_drop is not None
            # a removal ends when the robot is home again (or at the drop, if the run ended before that)
            t_end = (rec.t_end if rec.t_end is not None else rec.t_drop) if done else None
            objects.append(
                {
                    "name": spec.name,
                    "class": spec.object_class,
                    "robot": rec.robot if rec else None,
                    "t_start": _r(rec.t_start) if rec else None,
                    "t_grasp": _r(rec.t_grasp) if rec and rec.t_grasp is not None else None,
                    "t_lifted": _r(rec.t_lifted) if rec and rec.t_lifted is not None else None,
                    "t_drop": _r(rec.t_drop) if done else None,
                    "t_end": _r(t_end) if done else None,
                    "removal_time_s": _r(t_end - rec.t_start) if done else None,
                    "path_length_m": _r(rec.path_length_m) if rec else None,
                    "bin": in_bin,
                    "in_correct_bin": bool(in_bin and bins[in_bin].object_class == spec.object_class),
                }
            )
        order = {o["name"]: i for i, o in enumerate(objects)}
        removal_order = sorted((o for o in objects if o["t_drop"] is not None), key=lambda o: (o["t_drop"], order[o["name"]]))
        robots = {}
        for n in self.robot_names:
            mine = [o for o in objects if o["robot"] == n and o["removal_time_s"] is not None]
            use = self.time_use[n]
            span = max(sum(use.values()), 1e-9)
            robots[n] = {
                "objects": len(mine),
                **{k: _r(v) for k, v in use.items()},
                "idle_fraction": _r((use["idle_s"] + use["waiting_s"]) / span),
                "removal_time_s": _r(sum(o["removal_time_s"] for o in mine)),
                "path_length_m": _r(sum(o["path_length_m"] for o in mine)),
                "tool_path_total_m": _r(self.path_total[n]),
            }
        removed = sum(1 for o in w.objects.values() if o.removed)
        from .outcome import kept_events, object_reasons

        end = getattr(self, "end", "tree")
        held = {g.held: n for n, g in sv.grippers.items() if g.held is not None}
        reasons = object_reasons(self.cell, self.pack, objects, removed={n: o.removed for n, o in w.objects.items()},
                                 held=held, end=end, downed=self.downed | self._robots_down(),
                                 in_way_of_down=self.faults.left_to_down() + self.faults.dropped_outside if self.faults is not None else (),
                                 given_up=self._given_up(), never_seen=self._never_seen(),
                                 held_down=self._held_down())
        for o in objects:
            o["reason"] = reasons[o["name"]]
            o["held_by"] = held.get(o["name"])
        events, n_events = kept_events(sv.events)
        status = self.final_status.value if hasattr(self.final_status, "value") else str(self.final_status)
        return {
            "tree": str(self.tree_file.name),
            "cell": self.cell.name,
            "pack": self.pack.name,
            "planner": self.planner,
            "seed": self.opts.seed,
            "perception": self.cell.perception,
            "perception_weights": self.weights,  # None: the shipped weights (or oracle perception)
            "velocity_scaling": self.services.motion.opts.velocity_scaling,
            "acceleration_scaling": self.services.motion.opts.acceleration_scaling,
            "status": "INTERRUPTED" if end == "interrupted" else status,
            "tree_status": status,
            "end": end,
            "time_limit_s": self.opts.time_limit_s,
            "time_limit_reached": end == "time limit",
            "complete": all(o["in_correct_bin"] for o in objects) and not self.monitor.collisions,
            "stall": self.stall,
            "yields": [(_r(t), text) for t, text in sv.coordinator.history],
            "robots": robots,
            "objects": objects,
            "removal_order": [o["name"] for o in removal_order],
            "removed": removed,
            "in_correct_bin": sum(o["in_correct_bin"] for o in objects),
            "total": len(objects),
            "makespan_s": _r(max((o["t_drop"] for o in objects if o["t_drop"] is not None), default=0.0)),
            "serial_s": _serial_s(objects, self.pack),
            "critical_path_s": _critical_path_s(objects, self.pack),
            "sim_time_s": _r(w.time),
            "collisions": len(self.monitor.collisions),
            "protective_stops": len(self.monitor.protective_stops),
            "collision_events": [vars(c) for c in self.monitor.collisions[:50]],
            "min_separation_m": _r(self.monitor.min_separation_m, 4),
            "safety_distance_m": self.cell.safety_distance_m,
            "below_safety_steps": self.monitor.below_safety_steps,
            "tracks": {s.value: sum(1 for t in sv.model.tracks.values() if t.state == s) for s in TrackState},
            "detections_refused": sv.model.refused,  # over the tray's walls below the rim (worldmodel.TrayGate)
            "planning": sv.motion.stats.summary(),
            "wall_time_s": _r(self.wall_time_s, 2),
            "warnings": self.warnings,  # what the validator warned of before the run (validation.cell_pack_warnings)
            "events": [(_r(t), lvl, txt) for t, lvl, txt in events],
            "events_total": n_events,  # "events" is the last EVENTS_KEPT of them when there were more
            "faults": self._faults_report(objects),
        }

    def _robots_down(self) -> set[str]:
        return set(self.faults.injector.down) if self.faults is not None else set()

    def _faults_report(self, objects: list[dict]) -> dict:
        from .faults.runtime import faults_block

        if self.faults is None:
            return faults_block(None)
        right = {o["name"]: o["in_correct_bin"] for o in objects}
        return self.faults.report(lambda name: right.get(name, False))

    def close(self) -> None:
        self.services.motion.scene.close()
        self.world.close()


def _serial_s(objects: list[dict], pack: PackConfig) -> float | None:
    """When what covers everything was grasped (nothing else can start before): the serial part of the work."""
    grasps = [o["t_grasp"] for o, spec in zip(objects, pack.objects) if "*" in spec.covers and o["t_grasp"] is not None]
    return _r(max(grasps)) if grasps else None


def _critical_path_s(objects: list[dict], pack: PackConfig) -> float | None:
    """The longest chain of picks the pack's precedence forces, timed by this run (``coordination.bounds``)."""
    cp = critical_path_s(objects, must_go_first(pack))
    return _r(cp) if cp is not None else None


def _r(x: float, nd: int = 3) -> float:
    return float(round(float(x), nd))


def run_episode(opts: RunOptions, on_tick=None) -> dict:
    ep = Episode(opts, on_tick)
    try:
        return ep.run()
    finally:
        ep.close()
