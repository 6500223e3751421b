"""Feeds one episode into a Recorder: robots, objects, cameras, paths, tree status changes, events, metrics.

Why a bridge apart from the Recorder: the Recorder knows Rerun, not robots; this module knows the episode
(world, services, tree) and decides what a user wants to look at, tick by tick, cheaply.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import py_trees

from bt_disasm.behaviours.base import OBJECTS_KEY
from bt_disasm.sim.kinematics import quat_from_matrix
from bt_disasm.sim.urdf import LINK_SHAPES

from .frames import CameraFrame, Detection2D, Geometry
from .process import RecorderProcess


BLACKBOARD_LOG = "log/blackboard"
COORDINATION_LOG = "log/coordination"
_INVALID = py_trees.common.Status.INVALID


def _rgb(c) -> tuple[int, int, int]:
    return tuple(int(round(255 * v)) for v in c[:3])  # type: ignore[return-value]


def _shape_geometry(s) -> Geometry:
    from bt_disasm.sim._pybullet import p

    q = p.getQuaternionFromEuler(s.rpy)
    return Geometry(kind=s.kind, size=tuple(s.size), position=tuple(s.xyz), quaternion_xyzw=tuple(q), color=_rgb(s.rgba))


class EpisodeRecorder:
    def __init__(self, path: Path, episode, recording_id: str):
        self.ep = episode
        w = episode.world
        self.link_names = {n: list(r.links) for n, r in w.robots.items()}
        # Rerun runs in a process of its own (process.py): this loop only queues the calls
        self.rec = RecorderProcess(path, recording_id=recording_id, robots=self.link_names, cameras=list(w.robots))
        classes = list(episode.pack.classes)
        self.class_ids = {c: i + 1 for i, c in enumerate(classes)}
        palette = [(40, 120, 230), (240, 220, 40), (230, 60, 50), (150, 90, 200), (90, 90, 90), (170, 170, 185)]
        ctx = {i + 1: (c, palette[i % len(palette)]) for i, c in enumerate(classes)}
        ctx[len(classes) + 1] = ("robot", (60, 200, 255))
        ctx[len(classes) + 2] = ("fixture", (110, 110, 110))
        self.robot_id, self.fixture_id = len(classes) + 1, len(classes) + 2
        self.rec.log_annotation_context(ctx)
        for name, r in w.robots.items():
            for link in r.links:
                shapes = LINK_SHAPES.get(link, ())
                if shapes:
                    self.rec.log_static_geometry(f"world/robots/{name}/{link}", [_shape_geometry(s) for s in shapes])
        for b in w.fixtures:
            self.rec.log_static_geometry(f"world/cell/{b.name}", [Geometry("box", b.size, b.center, quaternion_xyzw=b.quaternion_xyzw, color=_rgb(b.color))])
        for name, o in w.objects.items():
            s = o.spec
            kind = "box" if s.shape == "box" else "cylinder"
            self.rec.log_static_geometry(f"world/objects/{name}", [Geometry(kind, tuple(s.size), color=_rgb(s.color))])
        self.object_names = tuple(w.objects)
        self._statuses: dict[str, py_trees.common.Status] = {}  # node name -> its last logged status
        self._nodes: list | None = None
        self._last: list = []  # the nodes' statuses at the last tick
        self._unique = True  # node names are unique (then a status unchanged since the last tick was logged)
        self._n_events = 0
        self._n_faults = 0
        self._n_res = 0
        self._n_paths = 0
        self._n_decisions = 0
        self._robot_bodies = [r.body for r in w.robots.values()]
        # who may read and write the shared object list (py_trees' blackboard metadata), then every write as it
        # happens (its activity stream)
        bb = py_trees.blackboard.Blackboard
        meta = bb.metadata.get(OBJECTS_KEY)
        if meta is not None:
            names = lambda ids: sorted({bb.clients.get(i, "?").removesuffix(".objects") for i in ids})  # noqa: E731
            readers, writers = names(meta.read), names(meta.write)
            self.rec.log_event(0, 0.0, f"{OBJECTS_KEY}: written by {len(writers)} nodes: {', '.join(writers)}", "INFO", entity=BLACKBOARD_LOG)
            self.rec.log_event(0, 0.0, f"{OBJECTS_KEY}: read by {len(readers)} nodes: {', '.join(readers)}", "INFO", entity=BLACKBOARD_LOG)
        self._own_stream = bb.activity_stream is None
        if self._own_stream:
            bb.enable_activity_stream(maximum_size=100000)

    def _node_path(self, node) -> str:
        return node.name.removeprefix("robots.").replace(".", "/")

    def after_tick(self, tick: int) -> None:
        self._log_tick(tick)
        self.rec.send()

    def _log_tick(self, tick: int) -> None:
        ep, rec = self.ep, self.rec
        w, sv = ep.world, ep.services
        t = w.time
        for n in w.robots:
            pos, quat = w.link_poses(n)
            rec.log_link_poses(tick, t, n, pos, quat)
        rec.log_object_poses(tick, t, self.object_names, *w.object_poses(self.object_names))
        if self._nodes is None:  # the tree's nodes in py_trees' iterate() order (its shape is fixed once built)
            self._nodes = list(ep.tree.root.iterate())
            self._unique = len({n.name for n in self._nodes}) == len(self._nodes)
        now = [node.status for node in self._nodes]
        if now != self._last or not self._unique:  # most ticks change no status: one list comparison
            statuses = self._statuses
            for node, new in zip(self._nodes, now):
                old = statuses.get(node.name, _INVALID)
                if new is not old:
                    rec.log_status_change(tick, t, self._node_path(node), old.value, new.value)
                    statuses[node.name] = new
            self._last = now
        for robot, (image, dets) in list(sv.last_frames.items()):
            # what perception *found* (oracle or learned masks), over the arms (known from proprioception)
            seg = np.zeros(image.seg_body.shape, np.int32)
            seg[np.isin(image.seg_body, self._robot_bodies)] = self.robot_id
            for d in dets:
                if d.mask is not None:
                    seg[d.mask] = self.class_ids.get(d.object_class, 0)
            R, tr = image.T_world_cam[:3, :3], image.T_world_cam[:3, 3]
            frame = CameraFrame(
                rgb=image.rgb,
                depth_m=image.depth_m,
                segmentation=seg,
                fx=float(image.K[0, 0]),
                fy=float(image.K[1, 1]),
                cx=float(image.K[0, 2]),
                cy=float(image.K[1, 2]),
                position=tr.tolist(),
                quaternion_xyzw=quat_from_matrix(R).tolist(),
                detections=[
                    Detection2D(d.object_class, d.box_xyxy, d.centroid_uv, d.score, d.grasp_point.tolist()) for d in dets
                ],
            )
            rec.log_camera(tick, t, robot, frame)
        sv.last_frames.clear()
        paths = sv.motion.planned_paths
        for robot, _, pts in paths[self._n_paths :]:
            rec.log_path(tick, t, robot, "planned", pts)
        self._n_paths = len(paths)
        for tt, lvl, txt in sv.events[self._n_events :]:
            rec.log_event(tick, t, txt, lvl)
        self._n_events = len(sv.events)
        stream = py_trees.blackboard.Blackboard.activity_stream
        if stream is not None:
            writers = dict.fromkeys(
                i.client_name.removesuffix(".objects") for i in stream.data if i.key == OBJECTS_KEY and i.activity_type in (py_trees.blackboard.ActivityType.WRITE, "WRITE")
            )
            for who in writers:
                rec.log_event(tick, t, f"{who} writes {OBJECTS_KEY}", "DEBUG", entity=BLACKBOARD_LOG)
            stream.clear()
        decisions = sv.coordinator.history
        for tt, txt in decisions[self._n_decisions :]:
            rec.log_event(tick, t, txt, "INFO", entity=COORDINATION_LOG)
        self._n_decisions = len(decisions)
        for tt, txt in sv.reservations.events[self._n_res :]:
            rec.log_event(tick, t, txt, "INFO", entity="log/reservations")
        self._n_res = len(sv.reservations.events)
        if sv.faults is not None:  # every injected fault, on its own log
            for f in sv.faults.injected[self._n_faults :]:
                rec.log_event(tick, t, str(f), "WARN", entity="log/faults")
            self._n_faults = len(sv.faults.injected)
        if tick % 30 == 0:  # the executed tool path grows along the timeline
            for robot, pts in getattr(ep, "executed", {}).items():
                if len(pts) > 1:
                    rec.log_path(tick, t, robot, "executed", np.array(pts))
        if tick % 3 == 0:
            rec.log_scalar(tick, t, "removed", float(sum(o.removed for o in w.objects.values())))
            rec.log_scalar(tick, t, "robot_separation_m", float(ep.monitor.last_separation_m))

    def log_activity(self, spans: list[dict]) -> None:
        """The Gantt spans (``bt_disasm.activity``): per robot a state lane of what it does
        (``activity/<robot>``) and one of the object it works on (``activity/<robot>/object``), plus a text
        line per span in ``log/activity``. Looks and plans take no sim time; they are shown as text only."""
        rec = self.rec
        tick_of = lambda t: int(round(t * self.ep.cell.tick_hz))  # noqa: E731
        by_robot: dict[str, list[dict]] = {}
        for s in spans:
            by_robot.setdefault(s["robot"], []).append(s)
        for robot, ss in by_robot.items():
            lane = f"activity/{robot}"
            timed = sorted((s for s in ss if s["t1"] > s["t0"]), key=lambda s: s["t0"])
            obj_prev = None
            for s in timed:
                rec.log_state(tick_of(s["t0"]), s["t0"], lane, s["kind"])
                obj = s["object"] or ""
                if obj != obj_prev:
                    rec.log_state(tick_of(s["t0"]), s["t0"], f"{lane}/object", obj)
                    obj_prev = obj
            if timed:
                rec.log_state(tick_of(timed[-1]["t1"]), timed[-1]["t1"], lane, "")
                rec.log_state(tick_of(timed[-1]["t1"]), timed[-1]["t1"], f"{lane}/object", "")
            for s in sorted(ss, key=lambda s: s["t0"]):
                if s["kind"] in ("perceive", "plan") or s["t1"] - s["t0"] >= 0.05:
                    what = f" {s['object']}" if s["object"] else ""
                    wall = f" ({s['wall_s'] * 1e3:.0f} ms compute)" if s.get("wall_s") is not None else ""
                    rec.log_event(tick_of(s["t0"]), s["t0"], f"{robot}: {s['kind']}{what} {s['t0']:.2f}-{s['t1']:.2f} s{wall}", "DEBUG" if s["kind"] in ("perceive", "plan") else "INFO", entity="log/activity")

    def close(self, report: dict) -> None:
        rec = self.rec
        w = self.ep.world
        for robot, pts in self.ep.executed.items():
            if len(pts) > 1:
                rec.log_path(self.ep.ticks, w.time, robot, "executed", np.array(pts))
        if self._own_stream:  # turned on for this recording only
            py_trees.blackboard.Blackboard.disable_activity_stream()
        rec.log_event(0, w.time, "report: " + json.dumps({k: report[k] for k in ("removed", "total", "makespan_s", "collisions", "min_separation_m")}), "INFO")
        rec.close()
