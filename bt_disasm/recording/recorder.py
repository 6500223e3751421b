"""One Rerun ``.rrd`` per episode, written through a private (non-global) ``RecordingStream``.

Why this layer exists: logging every link of every robot every tick with one ``log`` call each would cost more
than the simulation itself (~100 us per call). High-volume, fixed-shape data (link and object poses, scalars,
status changes, text logs) is buffered in numpy/lists and written with ``send_columns`` in batches; low-volume,
bulky data (camera frames, paths) is logged directly.

Entity layout (all poses are world-frame; every link/object entity is a direct child of its group):

- ``world``                                    ViewCoordinates RIGHT_HAND_Z_UP, AnnotationContext (static)
- ``world/robots/<robot>/<link>``              Transform3D per tick (timed); ``.../geom`` primitives (static)
- ``world/objects/<name>``                     Transform3D per tick while the object is listed; ``.../geom``
  primitives are logged (timed) when it first appears and cleared with the object when it disappears
- ``world/cell/...``                           any other geometry, static
- ``world/cameras/<cam>``                      Transform3D (camera in world, OpenCV axes RDF)
- ``world/cameras/<cam>/image``                Pinhole; children ``rgb`` (JPEG), ``depth``, ``segmentation``,
  ``detections/boxes`` (Boxes2D), ``detections/centroids`` (Points2D)
- ``world/detections/<cam>``                   Points3D at the detections' world points
- ``world/paths/<robot>/<kind>``               LineStrips3D, kind "planned" | "executed"
- ``tree/<node path>``                         StateChange (RUNNING/SUCCESS/FAILURE/INVALID) per node
- ``log/tree``, ``log/events``                 TextLog
- ``metrics/<name>``                           Scalars

Static vs timed: an entity/component logged both static and timed hides the timed rows, so static geometry
always lives on a ``geom`` child of the entity that carries the timed Transform3D.
"""

from __future__ import annotations

import colorsys
import os
import zlib
from pathlib import Path
from typing import Any, Sequence

import numpy as np
import pyarrow as pa
import rerun as rr

from .blueprint import make_blueprint
from .frames import CameraFrame, Detection2D, Geometry
from .inuse import hold, in_use, partial_path

__all__ = ["CameraFrame", "Detection2D", "Geometry", "Recorder", "label_color"]

OBJECTS_ROOT = "world/objects"
ROBOTS_ROOT = "world/robots"
CAMERAS_ROOT = "world/cameras"
PATHS_ROOT = "world/paths"
DETECTIONS_ROOT = "world/detections"
TREE_ROOT = "tree"
TREE_LOG = "log/tree"
EVENTS_LOG = "log/events"
METRICS_ROOT = "metrics"

_PATH_COLORS = {"planned": (255, 200, 40), "executed": (40, 220, 120)}
_LEVELS = {
    "TRACE": "TRACE",
    "DEBUG": "DEBUG",
    "INFO": "INFO",
    "WARN": "WARN",
    "WARNING": "WARN",
    "ERROR": "ERROR",
    "CRITICAL": "CRITICAL",
}


def label_color(label: str) -> tuple[int, int, int]:
    """A stable, saturated colour per label (the same label is the same colour in every view and episode)."""
    h = (zlib.crc32(label.encode()) % 360) / 360.0
    r, g, b = colorsys.hsv_to_rgb(h, 0.85, 1.0)
    return int(r * 255), int(g * 255), int(b * 255)


def _entity(*parts: str) -> str:
    """Join path parts, escaping characters that are special in Rerun entity paths (spaces, '?', ...)."""
    out: list[str] = []
    for p in parts:
        out.extend(rr.escape_entity_path_part(s) for s in str(p).split("/") if s)
    return "/".join(out)


def _status_str(status: Any) -> str:
    """py_trees ``Status`` members or plain strings -> "SUCCESS" etc."""
    value = getattr(status, "value", status)
    return str(value).upper()


# --------------------------------------------------------------------------------------------------------------
# Fast Transform3D columns
# --------------------------------------------------------------------------------------------------------------
class _ArrowBatch:
    """A ``ComponentBatchLike`` over a ready pyarrow array (a zero-copy slice of one per-flush array)."""

    __slots__ = ("_array", "_descriptor")

    def __init__(self, descriptor: Any, array: pa.Array) -> None:
        self._descriptor = descriptor
        self._array = array

    def component_descriptor(self) -> Any:
        return self._descriptor

    def as_arrow_array(self) -> pa.Array:
        return self._array


_POSE_SCHEMA: tuple[Any, Any, pa.DataType, pa.DataType] | None = None


def _pose_schema() -> tuple[Any, Any, pa.DataType, pa.DataType]:
    """Descriptors and arrow types of Transform3D translation/quaternion, taken from the SDK itself."""
    global _POSE_SCHEMA
    if _POSE_SCHEMA is None:
        cols = list(rr.Transform3D.columns(translation=np.zeros((1, 3)), quaternion=np.array([[0.0, 0, 0, 1]])))
        by_name = {str(c.component_descriptor().component): c for c in cols}
        t = by_name["Transform3D:translation"]
        q = by_name["Transform3D:quaternion"]
        _POSE_SCHEMA = (
            t.component_descriptor(),
            q.component_descriptor(),
            t.component_batch.as_arrow_array().type,
            q.component_batch.as_arrow_array().type,
        )
    return _POSE_SCHEMA


class _PoseBuffer:
    """Rows of (tick, sim_time, L positions, L quaternions) for a fixed list of entities, flushed as columns.

    One flush is one ``send_columns`` per entity; the arrow arrays are built once per flush for all entities
    and sliced (zero-copy), which is ~3x cheaper than ``Transform3D.columns`` per entity.
    """

    def __init__(self, entities: Sequence[str], capacity: int) -> None:
        self.entities = list(entities)
        n = len(self.entities)
        self.capacity = max(1, capacity)
        self.ticks = np.empty(self.capacity, np.int64)
        self.times = np.empty(self.capacity, np.float64)
        self.pos = np.empty((self.capacity, n, 3), np.float32)
        self.quat = np.empty((self.capacity, n, 4), np.float32)
        self.n = 0

    def append(self, tick: int, sim_time: float, positions: np.ndarray, quats: np.ndarray) -> bool:
        """Adds one row; returns True when the buffer is full."""
        i = self.n
        self.ticks[i] = tick
        self.times[i] = sim_time
        self.pos[i] = positions
        self.quat[i] = quats
        self.n = i + 1
        return self.n >= self.capacity

    def flush(self, rec: rr.RecordingStream) -> None:
        n = self.n
        if n == 0 or not self.entities:
            self.n = 0
            return
        d_t, d_q, ty_t, ty_q = _pose_schema()
        # Copies: the SDK may keep zero-copy references to these arrays after send_columns returns, and the
        # buffers are reused for the next batch.
        indexes = [
            rr.TimeColumn("tick", sequence=self.ticks[:n].copy()),
            rr.TimeColumn("sim_time", duration=self.times[:n].copy()),
        ]
        # entity-major so that each entity's rows are one contiguous slice
        pos = self.pos[:n].transpose(1, 0, 2).copy(order="C").reshape(-1)
        quat = self.quat[:n].transpose(1, 0, 2).copy(order="C").reshape(-1)
        arr_t = pa.FixedSizeListArray.from_arrays(pa.array(pos), type=ty_t)
        arr_q = pa.FixedSizeListArray.from_arrays(pa.array(quat), type=ty_q)
        offsets = np.arange(n + 1, dtype=np.int32)
        for j, entity in enumerate(self.entities):
            rec.send_columns(
                entity,
                indexes=indexes,
                columns=[
                    rr.ComponentColumn(d_t, _ArrowBatch(d_t, arr_t.slice(j * n, n)), offsets=offsets),
                    rr.ComponentColumn(d_q, _ArrowBatch(d_q, arr_q.slice(j * n, n)), offsets=offsets),
                ],
            )
        self.n = 0


class _RowBuffer:
    """Per-entity lists of (tick, sim_time, *values) for low-rate, variable-entity data."""

    __slots__ = ("ticks", "times", "values")

    def __init__(self, n_values: int) -> None:
        self.ticks: list[int] = []
        self.times: list[float] = []
        self.values: list[list[Any]] = [[] for _ in range(n_values)]

    def indexes(self) -> list[rr.TimeColumn]:
        return [
            rr.TimeColumn("tick", sequence=np.asarray(self.ticks, np.int64)),
            rr.TimeColumn("sim_time", duration=np.asarray(self.times, np.float64)),
        ]

    def clear(self) -> None:
        self.ticks.clear()
        self.times.clear()
        for v in self.values:
            v.clear()


# --------------------------------------------------------------------------------------------------------------
# Recorder
# --------------------------------------------------------------------------------------------------------------
class Recorder:
    """Writes one episode to ``path`` (a complete .rrd after ``close()``).

    While recording, data goes to ``<path>.part``; ``close()`` flushes, finishes the file and renames it to
    ``path``, so a file at ``path`` is always complete and an interrupted run leaves a clearly marked ``.part``.
    Use as a context manager or call ``close()`` (idempotent).

    Options: ``flush_every`` ticks between batched writes; ``camera_every`` logs every n-th frame of each
    camera; ``dense_every`` logs depth and segmentation with every n-th *logged* frame (RGB and detections are
    always logged); ``jpeg_quality`` (None = raw RGB); ``image_plane_distance`` sets the frustum size in 3D.
    """

    def __init__(
        self,
        path: str | Path,
        *,
        recording_id: str,
        robots: dict[str, list[str]],
        cameras: list[str],
        application_id: str = "bt_disasm",
        flush_every: int = 200,
        camera_every: int = 1,
        dense_every: int = 1,
        jpeg_quality: int | None = 85,
        image_plane_distance: float = 0.12,
        blueprint_kwargs: dict[str, Any] | None = None,
    ) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.partial_path = partial_path(self.path)
        self.robots = {r: list(links) for r, links in robots.items()}
        self.cameras = list(cameras)
        self.flush_every = max(1, int(flush_every))
        self.camera_every = max(1, int(camera_every))
        self.dense_every = max(1, int(dense_every))
        self.jpeg_quality = jpeg_quality
        self.image_plane_distance = image_plane_distance
        self._closed = False

        self.rec = rr.RecordingStream(application_id, recording_id=recording_id)
        self.blueprint = make_blueprint(self.robots, self.cameras, **(blueprint_kwargs or {}))
        if in_use(self.path):
            raise FileExistsError(f"another run is recording to {self.path} now (it holds {self.partial_path})")
        if self.partial_path.exists():  # an interrupted run's
            self.partial_path.unlink()
        self.rec.save(self.partial_path)
        self._lock = hold(self.partial_path)  # another run given the same path is refused while this one writes
        try:
            self.rec.send_recording_name(self.path.stem)
            # Sent first so that even an interrupted (.part) file opens on the intended layout.
            self.rec.send_blueprint(self.blueprint, make_active=True, make_default=True)
            self.rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        except BaseException:
            self.rec.disconnect()
            self._release()
            self.partial_path.unlink(missing_ok=True)
            raise

        # poses
        self._robot_buffers = {
            r: _PoseBuffer([_entity(ROBOTS_ROOT, r, link) for link in links], self.flush_every)
            for r, links in self.robots.items()
        }
        self._obj_names: tuple[str, ...] = ()
        self._obj_buffer = _PoseBuffer([], self.flush_every)
        self._obj_paths: dict[str, str] = {}
        self._obj_geoms: dict[str, list[Geometry]] = {}
        self._obj_visible: set[str] = set()

        # low-rate buffers
        self._scalars: dict[str, _RowBuffer] = {}  # entity -> values[0]=float
        self._scalar_by_name: dict[str, _RowBuffer] = {}
        self._texts: dict[str, _RowBuffer] = {}  # entity -> values[0]=text, values[1]=level
        self._states: dict[str, _RowBuffer] = {}  # entity -> values[0]=state
        self._state_paths: dict[str, str] = {}
        self._last_flush_tick: int | None = None
        self._last_tick = 0
        self._last_time = 0.0

        self._camera_count: dict[str, int] = {}
        self._camera_logged: dict[str, int] = {}

    # ---------------------------------------------------------------------------------------------- lifecycle
    def __enter__(self) -> Recorder:
        return self

    def __exit__(self, exc_type: Any, exc: Any, tb: Any) -> None:
        if exc_type is not None and not self._closed:
            self.log_event(self._last_tick, self._last_time, f"episode aborted: {exc_type.__name__}: {exc}", "ERROR")
        self.close()

    @property
    def closed(self) -> bool:
        return self._closed

    def close(self) -> None:
        """Flushes every buffer, finishes the file and moves it to ``path``. Safe to call twice."""
        if self._closed:
            return
        self._closed = True
        self.flush()
        self.rec.flush()
        self.rec.disconnect()
        try:
            os.replace(self.partial_path, self.path)
        finally:
            self._release()

    def _release(self) -> None:
        if self._lock is not None:
            self._lock.close()
            self._lock = None

    def flush(self) -> None:
        """Writes all buffered rows now (done automatically every ``flush_every`` ticks and at close)."""
        rec = self.rec
        for buf in self._robot_buffers.values():
            buf.flush(rec)
        self._obj_buffer.flush(rec)
        for entity, b in self._scalars.items():
            if b.ticks:
                rec.send_columns(entity, indexes=b.indexes(), columns=rr.Scalars.columns(scalars=b.values[0]))
                b.clear()
        for entity, b in self._texts.items():
            if b.ticks:
                rec.send_columns(
                    entity, indexes=b.indexes(), columns=rr.TextLog.columns(text=b.values[0], level=b.values[1])
                )
                b.clear()
        for entity, b in self._states.items():
            if b.ticks:
                rec.send_columns(entity, indexes=b.indexes(), columns=rr.StateChange.columns(state=b.values[0]))
                b.clear()

    def _check(self) -> None:
        if self._closed:
            raise RuntimeError(f"Recorder for {self.path} is closed")

    def _tick(self, tick: int, sim_time: float) -> None:
        """Book-keeping shared by all timed calls: periodic flush."""
        self._last_tick, self._last_time = tick, sim_time
        if self._last_flush_tick is None:
            self._last_flush_tick = tick
        elif tick - self._last_flush_tick >= self.flush_every:
            self._last_flush_tick = tick
            self.flush()

    def _set_time(self, tick: int, sim_time: float) -> None:
        self.rec.set_time("tick", sequence=int(tick))
        self.rec.set_time("sim_time", duration=float(sim_time))

    # ---------------------------------------------------------------------------------------------- geometry
    def log_static_geometry(self, entity: str, geoms: list[Geometry]) -> None:
        """Geometry of a link, object or fixture in its own frame, on ``<entity>/geom``.

        Robot links and cell fixtures are logged static. Objects (``world/objects/<name>``) appear and
        disappear, and a timed Clear cannot hide static data, so their geometry is kept here and logged (timed)
        whenever the object appears in ``log_object_poses``; an object that is never posed is never drawn.
        """
        self._check()
        entity = entity.strip("/")
        prefix = OBJECTS_ROOT + "/"
        if entity.startswith(prefix) and "/" not in entity[len(prefix):]:
            name = entity[len(prefix):]
            self._obj_geoms[name] = list(geoms)
            if name in self._obj_visible:  # already on screen: draw it from now on
                self._set_time(self._last_tick, self._last_time)
                self._log_geoms(self._obj_path(name) + "/geom", geoms, static=False)
            return
        self._log_geoms(entity + "/geom", geoms, static=True)

    def _log_geoms(self, path: str, geoms: list[Geometry], *, static: bool) -> None:
        by_kind: dict[str, list[Geometry]] = {}
        for g in geoms:
            by_kind.setdefault(g.kind, []).append(g)
        for kind, gs in by_kind.items():
            centers = np.array([g.position for g in gs], np.float32).reshape(-1, 3)
            quats = np.array([g.quaternion_xyzw for g in gs], np.float32).reshape(-1, 4)
            colors = np.array([g.color[:3] for g in gs], np.uint8).reshape(-1, 3)
            if kind == "box":
                arch: Any = rr.Boxes3D(
                    half_sizes=np.array([g.size[:3] for g in gs], np.float32) / 2.0,
                    centers=centers,
                    quaternions=quats,
                    colors=colors,
                    fill_mode="solid",
                )
            elif kind == "cylinder":
                arch = rr.Cylinders3D(
                    radii=[g.size[0] for g in gs],
                    lengths=[g.size[1] for g in gs],
                    centers=centers,
                    quaternions=quats,
                    colors=colors,
                    fill_mode="solid",
                )
            elif kind == "sphere":
                arch = rr.Ellipsoids3D(
                    half_sizes=[[g.size[0]] * 3 for g in gs],
                    centers=centers,
                    quaternions=quats,
                    colors=colors,
                    fill_mode="solid",
                )
            elif kind == "capsule":
                # Rerun's capsule runs from (0,0,0) to (0,0,length); PyBullet's is centred on its frame.
                lengths = np.array([g.size[1] for g in gs], np.float32)
                axis = _rotate(quats, np.array([0.0, 0.0, 1.0], np.float32))
                arch = rr.Capsules3D(
                    radii=[g.size[0] for g in gs],
                    lengths=lengths,
                    translations=centers - axis * (lengths[:, None] / 2.0),
                    quaternions=quats,
                    colors=colors,
                )
            else:
                raise ValueError(f"unknown geometry kind {kind!r} for {path} (box, cylinder, sphere, capsule)")
            self.rec.log(path, arch, static=static)

    # ---------------------------------------------------------------------------------------------- poses
    def log_link_poses(
        self, tick: int, sim_time: float, robot: str, positions: np.ndarray, quats_xyzw: np.ndarray
    ) -> None:
        """World poses of all links of ``robot`` (in ``robots[robot]`` order), buffered."""
        self._check()
        buf = self._robot_buffers[robot]
        try:
            full = buf.append(tick, sim_time, positions, quats_xyzw)
        except ValueError as e:
            raise ValueError(
                f"log_link_poses({robot!r}): expected positions ({len(buf.entities)}, 3) and quaternions "
                f"({len(buf.entities)}, 4) in the order of robots[{robot!r}], got "
                f"{np.shape(positions)} and {np.shape(quats_xyzw)}"
            ) from e
        if full:
            buf.flush(self.rec)
        self._tick(tick, sim_time)

    def _obj_path(self, name: str) -> str:
        p = self._obj_paths.get(name)
        if p is None:
            p = self._obj_paths[name] = _entity(OBJECTS_ROOT, name)
        return p

    def log_object_poses(
        self, tick: int, sim_time: float, names: Sequence[str], positions: np.ndarray, quats: np.ndarray
    ) -> None:
        """World poses of the listed objects, buffered. An object missing from a later call is cleared."""
        self._check()
        key = names if isinstance(names, tuple) else tuple(names)
        if key != self._obj_names:
            self._change_objects(tick, sim_time, key)
        buf = self._obj_buffer
        try:
            full = buf.append(tick, sim_time, positions, quats)
        except ValueError as e:
            raise ValueError(
                f"log_object_poses: {len(key)} names need positions ({len(key)}, 3) and quaternions "
                f"({len(key)}, 4), got {np.shape(positions)} and {np.shape(quats)}"
            ) from e
        if full:
            buf.flush(self.rec)
        self._tick(tick, sim_time)

    def _change_objects(self, tick: int, sim_time: float, names: tuple[str, ...]) -> None:
        self._obj_buffer.flush(self.rec)
        new = set(names)
        gone = self._obj_visible - new
        came = new - self._obj_visible
        if gone or came:
            self._set_time(tick, sim_time)
            for name in sorted(gone):
                self.rec.log(self._obj_path(name), rr.Clear(recursive=True))
            for name in sorted(came):
                geoms = self._obj_geoms.get(name)
                if geoms:
                    self._log_geoms(self._obj_path(name) + "/geom", geoms, static=False)
        self._obj_visible = new
        self._obj_names = names
        self._obj_buffer = _PoseBuffer([self._obj_path(n) for n in names], self.flush_every)

    # ---------------------------------------------------------------------------------------------- cameras
    def log_camera(self, tick: int, sim_time: float, camera: str, frame: CameraFrame) -> None:
        """Camera pose, intrinsics, JPEG RGB, depth, segmentation and detections (2D boxes/centroids, 3D points)."""
        self._check()
        count = self._camera_count.get(camera, 0)
        self._camera_count[camera] = count + 1
        if count % self.camera_every:
            return
        logged = self._camera_logged.get(camera, 0)
        self._camera_logged[camera] = logged + 1
        dense = logged % self.dense_every == 0

        rec = self.rec
        self._set_time(tick, sim_time)
        base = _entity(CAMERAS_ROOT, camera)
        img = base + "/image"
        rgb = np.asarray(frame.rgb)
        if rgb.ndim == 3 and rgb.shape[2] == 4:
            rgb = rgb[:, :, :3]
        rgb = np.ascontiguousarray(rgb, dtype=np.uint8)
        h, w = rgb.shape[:2]

        rec.log(base, rr.Transform3D(translation=np.asarray(frame.position, np.float64),
                                     quaternion=np.asarray(frame.quaternion_xyzw, np.float64)))
        rec.log(
            img,
            rr.Pinhole(
                focal_length=[float(frame.fx), float(frame.fy)],
                principal_point=[float(frame.cx), float(frame.cy)],
                resolution=[w, h],
                camera_xyz=rr.ViewCoordinates.RDF,
                image_plane_distance=self.image_plane_distance,
            ),
        )
        image = rr.Image(rgb, color_model="RGB")
        rec.log(img + "/rgb", image.compress(jpeg_quality=self.jpeg_quality) if self.jpeg_quality else image)
        if dense:
            if frame.depth_m is not None:
                depth = np.asarray(frame.depth_m, np.float32)
                valid = depth[np.isfinite(depth) & (depth > 0)]
                rng = (float(valid.min()), float(valid.max()) + 1e-3) if valid.size else None
                rec.log(img + "/depth", rr.DepthImage(depth, meter=1.0, depth_range=rng))
            if frame.segmentation is not None:
                rec.log(img + "/segmentation", rr.SegmentationImage(_compact_ids(frame.segmentation)))

        dets = list(frame.detections or [])
        world_3d = _entity(DETECTIONS_ROOT, camera)
        if not dets:
            rec.log(img + "/detections", rr.Clear(recursive=True))
            rec.log(world_3d, rr.Clear(recursive=False))
            return
        labels = [f"{d.label} {float(d.score):.2f}" for d in dets]
        colors = np.array([label_color(str(d.label)) for d in dets], np.uint8)
        rec.log(
            img + "/detections/boxes",
            rr.Boxes2D(
                array=np.array([list(d.box_xyxy)[:4] for d in dets], np.float32),
                array_format=rr.Box2DFormat.XYXY,
                labels=labels,
                colors=colors,
                show_labels=True,
            ),
        )
        rec.log(
            img + "/detections/centroids",
            rr.Points2D(np.array([list(d.centroid_uv)[:2] for d in dets], np.float32), colors=colors, radii=3.0),
        )
        wp = [(i, d.world_point) for i, d in enumerate(dets) if d.world_point is not None]
        if wp:
            rec.log(
                world_3d,
                rr.Points3D(
                    np.array([list(p)[:3] for _, p in wp], np.float32),
                    colors=colors[[i for i, _ in wp]],
                    labels=[labels[i] for i, _ in wp],
                    radii=0.01,
                ),
            )
        else:
            rec.log(world_3d, rr.Clear(recursive=False))

    # ---------------------------------------------------------------------------------------------- paths/logs
    def log_path(self, tick: int, sim_time: float, robot: str, kind: str, points: np.ndarray) -> None:
        """A tool path (N,3) in the world: kind "planned" or "executed". Replaces the robot's previous one."""
        self._check()
        self._set_time(tick, sim_time)
        pts = np.asarray(points, np.float32).reshape(-1, 3)
        path = _entity(PATHS_ROOT, robot, kind)
        if len(pts) < 2:
            self.rec.log(path, rr.Clear(recursive=False))
            return
        color = _PATH_COLORS.get(kind, label_color(kind))
        self.rec.log(path, rr.LineStrips3D([pts], colors=[color], radii=0.004, labels=[f"{robot} {kind}"]))

    def log_status_change(self, tick: int, sim_time: float, node_path: str, old: Any, new: Any) -> None:
        """A behaviour changed status: a TextLog line on ``log/tree`` and a StateChange on ``tree/<node_path>``."""
        self._check()
        old_s, new_s = _status_str(old), _status_str(new)
        self._text(TREE_LOG, tick, sim_time, f"{node_path}: {old_s} -> {new_s}", "WARN" if new_s == "FAILURE" else "INFO")
        entity = self._state_paths.get(node_path)
        if entity is None:
            entity = self._state_paths[node_path] = _entity(TREE_ROOT, node_path)
        b = self._states.get(entity)
        if b is None:
            b = self._states[entity] = _RowBuffer(1)
        b.ticks.append(int(tick))
        b.times.append(float(sim_time))
        b.values[0].append(new_s)
        self._tick(tick, sim_time)

    def log_state(self, tick: int, sim_time: float, entity: str, value: str) -> None:
        """A StateChange on ``entity`` (an empty ``value`` ends the state: a gap in the timeline), buffered."""
        self._check()
        b = self._states.get(entity)
        if b is None:
            b = self._states[entity] = _RowBuffer(1)
        b.ticks.append(int(tick))
        b.times.append(float(sim_time))
        b.values[0].append(str(value))
        self._tick(tick, sim_time)

    def log_event(self, tick: int, sim_time: float, text: str, level: str = "INFO", entity: str = EVENTS_LOG) -> None:
        """A free-text event (claims, reservations, near misses, ...), buffered."""
        self._check()
        self._text(_entity(entity), tick, sim_time, str(text), _LEVELS.get(str(level).upper(), str(level).upper()))
        self._tick(tick, sim_time)

    def _text(self, entity: str, tick: int, sim_time: float, text: str, level: str) -> None:
        b = self._texts.get(entity)
        if b is None:
            b = self._texts[entity] = _RowBuffer(2)
        b.ticks.append(int(tick))
        b.times.append(float(sim_time))
        b.values[0].append(text)
        b.values[1].append(level)

    def log_scalar(self, tick: int, sim_time: float, name: str, value: float) -> None:
        """A metric sample on ``metrics/<name>`` (``name`` may contain '/'), buffered."""
        self._check()
        b = self._scalar_by_name.get(name)
        if b is None:
            entity = _entity(METRICS_ROOT, name)
            b = self._scalars.get(entity)
            if b is None:
                b = self._scalars[entity] = _RowBuffer(1)
            self._scalar_by_name[name] = b
        b.ticks.append(int(tick))
        b.times.append(float(sim_time))
        b.values[0].append(float(value))
        self._tick(tick, sim_time)

    def log_annotation_context(self, class_ids: dict[int, tuple[str, tuple[int, int, int]]]) -> None:
        """Labels and colours of segmentation ids (static on ``world``, so every camera image uses it)."""
        self._check()
        infos = [rr.AnnotationInfo(id=int(i), label=str(lbl), color=tuple(col)[:3]) for i, (lbl, col) in class_ids.items()]
        self.rec.log("world", rr.AnnotationContext(infos), static=True)


def _compact_ids(seg: np.ndarray) -> np.ndarray:
    """Segmentation ids in the smallest unsigned type that holds them (Rerun class ids are u16)."""
    seg = np.asarray(seg)
    if seg.size == 0:
        return seg.astype(np.uint16)
    lo, hi = int(seg.min()), int(seg.max())
    if lo < 0:
        seg = np.where(seg < 0, 0, seg)
    if hi < 256:
        return seg.astype(np.uint8)
    if hi < 65536:
        return seg.astype(np.uint16)
    return seg.astype(np.uint32)


def _rotate(quats_xyzw: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rotate vector v by each quaternion (x, y, z, w)."""
    q = np.asarray(quats_xyzw, np.float64).reshape(-1, 4)
    q = q / np.maximum(np.linalg.norm(q, axis=1, keepdims=True), 1e-12)
    xyz, w = q[:, :3], q[:, 3:4]
    t = 2.0 * np.cross(xyz, v)
    return (v + w * t + np.cross(xyz, t)).astype(np.float32)

